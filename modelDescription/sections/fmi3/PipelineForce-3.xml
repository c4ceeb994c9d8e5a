<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from modelDescription/sections/PipelineForce-3.xml by scripts/fmi3_description.py; do not edit: edit the FMI 2.0 file and regenerate. -->
<fmiModelDescription fmiVersion="3.0" modelName="PipelineForce" instantiationToken="{15fa952f-ea33-50d4-982d-9a288e50fd13}"
  description="Pumping force interval generator: two-cylinder piston pump with S-valve changeover; the net load of the concrete on each boom section 2..4 (section momentum balance: plug inertia -rho A l a(t) along the section, at the pin of its joint) or, as a named choice, the thrust on one elbow 2 sin(phi/2)(pA + rho A v^2); as an interval process with an admissible sample, or a DEM force table"
  author="boomsim" version="0.1.0" generationTool="boomsim fmi3-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PipelineForce" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="false" providesDirectionalDerivatives="false" canHandleVariableCommunicationStepSize="true" providesAdjointDerivatives="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="MPa"><BaseUnit kg="1" m="-1" s="-2" factor="1000000"/></Unit>
    <Unit name="m3/h"><BaseUnit m="3" s="-1" factor="0.0002777777777777778"/></Unit>
    <Unit name="MPa/m"><BaseUnit kg="1" m="-2" s="-2" factor="1000000"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.017453292519943295"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: bad input, calls out of order, failed steps"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logCalls" description="Every fmi3 function call (debug logging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time" unit="s"/>
    <Float64 name="l" valueReference="2" causality="parameter" variability="fixed" description="Length of boom section k along which the pipe runs (paper Table 1) (element i = 1…3 is k = 2…4)" unit="m" start="11.85 9.25 9">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="pipe_diameter" valueReference="10" causality="parameter" variability="fixed" description="Inner diameter of the delivery pipe (DN125)" unit="m" start="0.125"/>
    <Float64 name="inlet_length" valueReference="11" causality="parameter" variability="fixed" description="Pipe length from the pump outlet to the bend of joint 2 (along the chassis and up the turret)" unit="m" start="8.0"/>
    <Float64 name="inlet_rise" valueReference="12" causality="parameter" variability="fixed" description="Height of the bend of joint 2 above the pump outlet" unit="m" start="4.0"/>
    <Float64 name="bend_equivalent_length" valueReference="13" causality="parameter" variability="fixed" description="Friction-equivalent pipe length added for each bend passed" unit="m" start="1.0"/>
    <Float64 name="stroke_period" valueReference="14" causality="parameter" variability="fixed" description="Duration of one piston stroke (one S-valve changeover per stroke); 2.2 s = 27 strokes per minute" unit="s" start="2.2"/>
    <Float64 name="changeover_time_lower" valueReference="15" causality="parameter" variability="fixed" description="Duration of the S-valve changeover at the end of each stroke, lower end of its interval (typical S-valve swing 0.2-0.3 s on truck-mounted pumps; a typical range, not measured on this pump). The changeover ends with the stroke; its duration sets how hard the plug decelerates" unit="s" min="0" start="0.2"/>
    <Float64 name="changeover_time_upper" valueReference="18" causality="parameter" variability="fixed" description="Duration of the S-valve changeover at the end of each stroke, upper end of its interval (must be shorter than stroke_period)" unit="s" min="0" start="0.3"/>
    <Float64 name="pressure_drop" valueReference="16" causality="parameter" variability="fixed" description="Fraction of the outlet pressure lost at the deepest point of the changeover" unit="1" min="0" max="1" start="0.5"/>
    <Float64 name="flow_stall_lower" valueReference="17" causality="parameter" variability="fixed" description="Fraction of the flow lost at the deepest point of the changeover, lower end of its interval (the delivery hesitates between strokes and nearly stops while the S-valve swings: 0.8-1.0, a typical range, not measured on this pump)" unit="1" min="0" max="1" start="0.8"/>
    <Float64 name="flow_stall_upper" valueReference="19" causality="parameter" variability="fixed" description="Fraction of the flow lost at the deepest point of the changeover, upper end of its interval (1: the flow stops)" unit="1" min="0" max="1" start="1.0"/>
    <Float64 name="density_lower" valueReference="20" causality="parameter" variability="fixed" description="Fresh concrete density, lower end of its interval (fresh C30 concrete, 2400 +- 50 kg/m3: between the paper's mortar, 2200 kg/m3, and aggregate, 2600 kg/m3, Table 6; a typical range, not measured for this mix)" unit="kg/m3" start="2350.0"/>
    <Float64 name="density_upper" valueReference="21" causality="parameter" variability="fixed" description="Fresh concrete density, upper end of its interval" unit="kg/m3" start="2450.0"/>
    <Float64 name="p_outlet_lower" valueReference="22" causality="parameter" variability="fixed" description="Pump outlet pressure during delivery, lower end" unit="MPa" start="5.0"/>
    <Float64 name="p_outlet_upper" valueReference="23" causality="parameter" variability="fixed" description="Pump outlet pressure during delivery, upper end" unit="MPa" start="6.0"/>
    <Float64 name="flow_lower" valueReference="24" causality="parameter" variability="fixed" description="Mean concrete flow rate, lower end (a usual working rate for a 50 m boom pump, 60 +- 5 m3/h; the operator's setting, known to about that)" unit="m3/h" start="55.0"/>
    <Float64 name="flow_upper" valueReference="25" causality="parameter" variability="fixed" description="Mean concrete flow rate, upper end" unit="m3/h" start="65.0"/>
    <Float64 name="friction_lower" valueReference="26" causality="parameter" variability="fixed" description="Friction pressure gradient along the pipe at the mean flow, lower end" unit="MPa/m" start="0.05"/>
    <Float64 name="friction_upper" valueReference="27" causality="parameter" variability="fixed" description="Friction pressure gradient along the pipe at the mean flow, upper end" unit="MPa/m" start="0.07"/>
    <Float64 name="corr_time" valueReference="30" causality="parameter" variability="fixed" description="Correlation time l of the force interval process, rho(t) = exp(-|t|/l) (bind to the Boom FMU's)" unit="s" start="2.0"/>
    <Float64 name="corr_cross" valueReference="31" causality="parameter" variability="fixed" description="Uniform correlation between the three bend forces, in (-0.5, 1] (bind to the Boom FMU's)" unit="1" min="-0.5" max="1" start="0.0"/>
    <Int32 name="sample_seed" valueReference="40" causality="parameter" variability="tunable" description="Seed of the admissible sample (a function of seed and time only); 0: the zero realisation. Tunable for branching: changing it from 0 after initialisation starts a sample from that time, zero there, admissible with the zero history before" start="1"/>
    <Boolean name="sample_enabled" valueReference="41" causality="parameter" variability="fixed" description="Produce the admissible sample F_sample (off: F_sample = F_mid)" start="true"/>
    <Int32 name="sample_modes" valueReference="42" causality="parameter" variability="fixed" description="Karhunen-Loeve modes per channel in the sample" min="1" max="200" start="10"/>
    <Float64 name="sample_horizon" valueReference="43" causality="parameter" variability="fixed" description="Length of the interval carrying the Karhunen-Loeve basis; 0: the experiment's stop time (60 s if none). Beyond it the sample decays as exp(-t/l), which keeps it admissible" unit="s" min="0" start="0.0"/>
    <String name="force_table" valueReference="50" causality="parameter" variability="fixed" description="CSV force history (columns time, F2..F4, optional run), absolute or relative to the FMU's resources folder; empty: the physics model">
      <Start value=""/>
    </String>
    <Float64 name="table_rel_radius" valueReference="51" causality="parameter" variability="fixed" description="Relative radius of a single-run force table (F_rad = table_rel_radius |F|)" unit="1" min="0" start="0.1"/>
    <Boolean name="table_periodic" valueReference="52" causality="parameter" variability="fixed" description="Repeat the force table with its own length as period" start="false"/>
    <Int32 name="force_model" valueReference="53" causality="parameter" variability="fixed" description="0 (default): section momentum balance, the net load on each section (plug inertia -rho A l a(t) along its axis; pressure and steady flow give none); 1: thrust on one elbow, 2 sin(phi/2)(pA + rho A v^2) along its bisector (the load a clamp at the bend takes, not the net load on a section)" min="0" max="1" start="0"/>
    <Float64 name="radius_floor" valueReference="54" causality="parameter" variability="fixed" description="Smallest force radius at every joint: an allowance for what the model leaves out (partly empty end sections, slug impacts; about the weight of the concrete in the 4.25 m tip section, 1.2 kN); 0 = the model's exact range alone" unit="N" min="0" start="1000.0"/>
    <Float64 name="section_angle" valueReference="101" causality="input" variability="continuous" description="Absolute elevation of boom section k (the Boom FMU's output; section 1 is the vertical turret) (k = 1…4)" unit="deg" start="90.0 50.0 20.0 -10.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="F_mid" valueReference="202" causality="output" variability="continuous" initial="calculated" description="Midpoint of the force at joint k (N, signed along dir): force_model 0, the plug inertia of the concrete in section k's pipe along its axis, at the pin of joint k ((lower + upper)/2 of its exact range: every load of the box has zero mean over a stroke, the midpoint nearly so); force_model 1, the thrust on the elbow of joint k (element i = 1…3 is k = 2…4)" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_rad" valueReference="212" causality="output" variability="continuous" initial="calculated" description="Radius of the force interval at joint k: the exact range over the parameter box, at least radius_floor (element i = 1…3 is k = 2…4)" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dir_x" valueReference="222" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the unit force direction at joint k (force_model 0: the axis of section k, along the flow; 1: the elbow's bisector, out of the bend) (element i = 1…3 is k = 2…4)" unit="1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dir_z" valueReference="232" causality="output" variability="continuous" initial="calculated" description="Vertical (up) component of the unit force direction at joint k (element i = 1…3 is k = 2…4)" unit="1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_sample" valueReference="242" causality="output" variability="continuous" initial="calculated" description="One admissible realisation of the force at joint k (element i = 1…3 is k = 2…4)" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Fx_mid" valueReference="252" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the midpoint force at joint k (element i = 1…3 is k = 2…4)" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Fz_mid" valueReference="262" causality="output" variability="continuous" initial="calculated" description="Vertical component of the midpoint force at joint k (element i = 1…3 is k = 2…4)" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="bend_angle" valueReference="272" causality="output" variability="continuous" initial="calculated" description="Change of pipe direction at the bend of joint k (element i = 1…3 is k = 2…4)" unit="deg">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="pressure_mid" valueReference="282" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete pressure at the bend of joint k (element i = 1…3 is k = 2…4)" unit="MPa">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="p_outlet_mid" valueReference="290" causality="output" variability="continuous" initial="calculated" description="Midpoint of the pump outlet pressure, with the changeover pulsation" unit="MPa"/>
    <Float64 name="flow_mid" valueReference="291" causality="output" variability="continuous" initial="calculated" description="Midpoint of the instantaneous flow rate, with the changeover stall" unit="m3/h"/>
    <Float64 name="sample_norm" valueReference="292" causality="output" variability="continuous" initial="calculated" description="u^T P^-1 u of the sample history so far on the communication grid (admissible: &lt;= 1)" unit="1"/>
    <Float64 name="accel_mid" valueReference="293" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete's acceleration along the pipe from the flow pulsation (mean flow / pipe area x d(flow factor)/dt)" unit="m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="222" dependencies=""/>
    <Output valueReference="232" dependencies=""/>
    <Output valueReference="242" dependencies=""/>
    <Output valueReference="252" dependencies=""/>
    <Output valueReference="262" dependencies=""/>
    <Output valueReference="272" dependencies=""/>
    <Output valueReference="282" dependencies=""/>
    <Output valueReference="290" dependencies=""/>
    <Output valueReference="291" dependencies=""/>
    <Output valueReference="292" dependencies=""/>
    <Output valueReference="293" dependencies=""/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="262"/>
    <InitialUnknown valueReference="272"/>
    <InitialUnknown valueReference="282"/>
    <InitialUnknown valueReference="290"/>
    <InitialUnknown valueReference="291"/>
    <InitialUnknown valueReference="292"/>
    <InitialUnknown valueReference="293"/>
  </ModelStructure>
</fmiModelDescription>
