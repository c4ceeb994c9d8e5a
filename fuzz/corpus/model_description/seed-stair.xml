<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Stair (ends at 9 s)" guid="{5a1e7a1e-0000-4000-8000-000000000914}" description="Counts the seconds; asks to terminate at terminate_at" generationTool="boomsim tests" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="stair" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="false" canBeInstantiatedOnlyOncePerProcess="false"/>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.4"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output" variability="discrete" description="floor(time)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="terminate_at" valueReference="1" causality="parameter" variability="fixed" description="Time at which the FMU stops">
      <Real start="9"/>
    </ScalarVariable>
    <ScalarVariable name="terminate" valueReference="0" causality="parameter" variability="fixed" description="Ask to terminate at terminate_at (else a plain discard)">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
