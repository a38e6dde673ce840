<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FakeModel" guid="{fake-model-guid}"
  description="integrator y' = gain x used by the glue tests" generationTool="aerowrench"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FakeModel" canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="input" variability="continuous"
      description="input"><Real unit="1" start="0"/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="1" causality="parameter" variability="fixed"
      description="integrator gain, must be >= 0"><Real unit="1" start="2"/></ScalarVariable>
    <ScalarVariable name="tunable_offset" valueReference="2" causality="parameter"
      variability="tunable" description="added to y"><Real unit="1" start="0"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="3" causality="parameter" variability="fixed"
      description="a string parameter"><String start="fake"/></ScalarVariable>
    <ScalarVariable name="count" valueReference="4" causality="parameter" variability="fixed"
      description="an integer parameter"><Integer start="3" min="0" max="10"/></ScalarVariable>
    <ScalarVariable name="enabled" valueReference="5" causality="input" variability="discrete"
      description="a boolean input"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="y[1]" valueReference="7" causality="output" variability="continuous"
      description="integral of gain x plus tunable_offset"><Real unit="1"/></ScalarVariable>
    <ScalarVariable name="y[2]" valueReference="8" causality="output" variability="continuous"
      description="count, as a Real"><Real unit="1"/></ScalarVariable>
    <ScalarVariable name="time" valueReference="9" causality="independent"
      variability="continuous" description="time"><Real unit="s"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
