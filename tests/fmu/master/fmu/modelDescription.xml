<?xml version="1.0" encoding="UTF-8"?>
<!-- Test-only FMU for the bundled master: a first-order lag (or integrator) with a step
     counter, a Boolean threshold output, a String mode, an injectable fmi2Error and array
     inputs w[1..3] with gains gain[1..3] added to its input u. -->
<fmiModelDescription fmiVersion="2.0" modelName="AwTestLag"
    guid="{6b0f2c5e-aw01-4c1a-9d7e-test0lag0001}" generationTool="aerowrench tests"
    variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AwTestLag" canHandleVariableCommunicationStepSize="true"
      canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Gain"><Real unit="1"/></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"
        description="input (held over the step)"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous"
        initial="calculated" description="state x"><Real/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed"
        description="gain"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="tau" valueReference="3" causality="parameter" variability="fixed"
        description="time constant [s]"><Real unit="s" start="1"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="4" causality="parameter" variability="fixed"
        description="initial state"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="fail_time" valueReference="5" causality="parameter" variability="fixed"
        description="fmi2DoStep from t &gt;= fail_time returns fmi2Error; negative: never">
      <Real unit="s" start="-1"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="6" causality="output" variability="discrete"
        initial="calculated" description="number of completed doStep calls"><Integer/></ScalarVariable>
    <ScalarVariable name="above_half" valueReference="7" causality="output" variability="discrete"
        initial="calculated" description="y &gt; 0.5"><Boolean/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="8" causality="parameter" variability="fixed"
        description="lag: x' = (k u - x)/tau; integrator: x' = k u"><String start="lag"/></ScalarVariable>
    <ScalarVariable name="w[1]" valueReference="9" causality="input" variability="continuous"
        description="array input 1: the lag's input is u + sum gain[i] w[i]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="w[2]" valueReference="10" causality="input" variability="continuous"
        description="array input 2: the lag's input is u + sum gain[i] w[i]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="w[3]" valueReference="11" causality="input" variability="continuous"
        description="array input 3: the lag's input is u + sum gain[i] w[i]"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="gain[1]" valueReference="12" causality="parameter" variability="fixed"
        description="gain of w[1]"><Real declaredType="Gain" start="1"/></ScalarVariable>
    <ScalarVariable name="gain[2]" valueReference="13" causality="parameter" variability="fixed"
        description="gain of w[2]"><Real declaredType="Gain" start="1"/></ScalarVariable>
    <ScalarVariable name="gain[3]" valueReference="14" causality="parameter" variability="fixed"
        description="gain of w[3]"><Real declaredType="Gain" start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="5"/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
