<?xml version="1.0" encoding="UTF-8"?>
<!-- Test-only FMU for the bundled master: a first-order lag (or integrator) with a step
     counter, a Boolean threshold output, a String mode and an injectable fmi2Error. -->
<fmiModelDescription fmiVersion="2.0" modelName="AwTestLag"
    guid="{6b0f2c5e-aw01-4c1a-9d7e-test0lag0001}" generationTool="aerowrench tests"
    variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="AwTestLag" canHandleVariableCommunicationStepSize="true"
      canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"
        description="input (held over the step)"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous"
        initial="calculated" description="state x"><Real/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed"
        description="gain"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="tau" valueReference="3" causality="parameter" variability="fixed"
        description="time constant [s]"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="4" causality="parameter" variability="fixed"
        description="initial state"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="fail_time" valueReference="5" causality="parameter" variability="fixed"
        description="fmi2DoStep from t &gt;= fail_time returns fmi2Error; negative: never">
      <Real start="-1"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="6" causality="output" variability="discrete"
        initial="calculated" description="number of completed doStep calls"><Integer/></ScalarVariable>
    <ScalarVariable name="above_half" valueReference="7" causality="output" variability="discrete"
        initial="calculated" description="y &gt; 0.5"><Boolean/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="8" causality="parameter" variability="fixed"
        description="lag: x' = (k u - x)/tau; integrator: x' = k u"><String start="lag"/></ScalarVariable>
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
