<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from modelDescription/PipelineForce.xml for 7 sections by scripts/section_descriptions.py: edit that file, not this one -->
<fmiModelDescription fmiVersion="2.0" modelName="PipelineForce" guid="{107b18f0-50c8-577a-a731-3d3017ed0dc4}"
  description="Pumping force interval generator: two-cylinder piston pump with S-valve changeover; the net load of the concrete on each boom section 2..8 (section momentum balance: plug inertia -rho A l a(t) along the section, at the pin of its joint) or, as a named choice, the thrust on one elbow 2 sin(phi/2)(pA + rho A v^2); as an interval process with an admissible sample, or a DEM force table"
  author="boomsim" version="0.1.0" generationTool="boomsim fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PipelineForce" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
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
    <Category name="logCalls" description="Every fmi2 function call (debug logging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="l[2]" valueReference="2" causality="parameter" variability="fixed" description="Length of boom section 2 along which the pipe runs (paper Table 1)">
      <Real unit="m" start="11.85"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="l[3]" valueReference="3" causality="parameter" variability="fixed" description="Length of boom section 3 along which the pipe runs (paper Table 1)">
      <Real unit="m" start="9.25"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="l[4]" valueReference="4" causality="parameter" variability="fixed" description="Length of boom section 4 along which the pipe runs (paper Table 1)">
      <Real unit="m" start="9"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="l[5]" valueReference="5" causality="parameter" variability="fixed" description="Length of boom section 5 along which the pipe runs (paper Table 1)">
      <Real unit="m" start="11.635"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="l[6]" valueReference="6" causality="parameter" variability="fixed" description="Length of boom section 6 along which the pipe runs (paper Table 1)">
      <Real unit="m" start="7.31"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="l[7]" valueReference="7" causality="parameter" variability="fixed" description="Length of boom section 7 along which the pipe runs (paper Table 1)">
      <Real unit="m" start="4.25"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="l[8]" valueReference="8" causality="parameter" variability="fixed" description="Length of boom section 8 along which the pipe runs (paper Table 1)">
      <Real unit="m" start="4.25"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="pipe_diameter" valueReference="10" causality="parameter" variability="fixed" description="Inner diameter of the delivery pipe (DN125)">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="inlet_length" valueReference="11" causality="parameter" variability="fixed" description="Pipe length from the pump outlet to the bend of joint 2 (along the chassis and up the turret)">
      <Real unit="m" start="8.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="inlet_rise" valueReference="12" causality="parameter" variability="fixed" description="Height of the bend of joint 2 above the pump outlet">
      <Real unit="m" start="4.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="bend_equivalent_length" valueReference="13" causality="parameter" variability="fixed" description="Friction-equivalent pipe length added for each bend passed">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="stroke_period" valueReference="14" causality="parameter" variability="fixed" description="Duration of one piston stroke (one S-valve changeover per stroke); 2.2 s = 27 strokes per minute">
      <Real unit="s" start="2.2"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="changeover_time_lower" valueReference="15" causality="parameter" variability="fixed" description="Duration of the S-valve changeover at the end of each stroke, lower end of its interval (typical S-valve swing 0.2-0.3 s on truck-mounted pumps; a typical range, not measured on this pump). The changeover ends with the stroke; its duration sets how hard the plug decelerates">
      <Real unit="s" min="0" start="0.2"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="changeover_time_upper" valueReference="18" causality="parameter" variability="fixed" description="Duration of the S-valve changeover at the end of each stroke, upper end of its interval (must be shorter than stroke_period)">
      <Real unit="s" min="0" start="0.3"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="pressure_drop" valueReference="16" causality="parameter" variability="fixed" description="Fraction of the outlet pressure lost at the deepest point of the changeover">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="flow_stall_lower" valueReference="17" causality="parameter" variability="fixed" description="Fraction of the flow lost at the deepest point of the changeover, lower end of its interval (the delivery hesitates between strokes and nearly stops while the S-valve swings: 0.8-1.0, a typical range, not measured on this pump)">
      <Real unit="1" min="0" max="1" start="0.8"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="flow_stall_upper" valueReference="19" causality="parameter" variability="fixed" description="Fraction of the flow lost at the deepest point of the changeover, upper end of its interval (1: the flow stops)">
      <Real unit="1" min="0" max="1" start="1.0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="density_lower" valueReference="20" causality="parameter" variability="fixed" description="Fresh concrete density, lower end of its interval (fresh C30 concrete, 2400 +- 50 kg/m3: between the paper&#x27;s mortar, 2200 kg/m3, and aggregate, 2600 kg/m3, Table 6; a typical range, not measured for this mix)">
      <Real unit="kg/m3" start="2350.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="density_upper" valueReference="21" causality="parameter" variability="fixed" description="Fresh concrete density, upper end of its interval">
      <Real unit="kg/m3" start="2450.0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="p_outlet_lower" valueReference="22" causality="parameter" variability="fixed" description="Pump outlet pressure during delivery, lower end">
      <Real unit="MPa" start="5.0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="p_outlet_upper" valueReference="23" causality="parameter" variability="fixed" description="Pump outlet pressure during delivery, upper end">
      <Real unit="MPa" start="6.0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="flow_lower" valueReference="24" causality="parameter" variability="fixed" description="Mean concrete flow rate, lower end (a usual working rate for a 50 m boom pump, 60 +- 5 m3/h; the operator&#x27;s setting, known to about that)">
      <Real unit="m3/h" start="55.0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="flow_upper" valueReference="25" causality="parameter" variability="fixed" description="Mean concrete flow rate, upper end">
      <Real unit="m3/h" start="65.0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="friction_lower" valueReference="26" causality="parameter" variability="fixed" description="Friction pressure gradient along the pipe at the mean flow, lower end">
      <Real unit="MPa/m" start="0.05"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="friction_upper" valueReference="27" causality="parameter" variability="fixed" description="Friction pressure gradient along the pipe at the mean flow, upper end">
      <Real unit="MPa/m" start="0.07"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="corr_time" valueReference="30" causality="parameter" variability="fixed" description="Correlation time l of the force interval process, rho(t) = exp(-|t|/l) (bind to the Boom FMU&#x27;s)">
      <Real unit="s" start="2.0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="corr_cross" valueReference="31" causality="parameter" variability="fixed" description="Uniform correlation between the seven bend forces, in (-0.16666666666666666, 1] (bind to the Boom FMU&#x27;s)">
      <Real unit="1" min="-0.16666666666666666" max="1" start="0.0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="sample_seed" valueReference="40" causality="parameter" variability="tunable" description="Seed of the admissible sample (a function of seed and time only); 0: the zero realisation. Tunable for branching: changing it from 0 after initialisation starts a sample from that time, zero there, admissible with the zero history before">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="sample_enabled" valueReference="41" causality="parameter" variability="fixed" description="Produce the admissible sample F_sample (off: F_sample = F_mid)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="sample_modes" valueReference="42" causality="parameter" variability="fixed" description="Karhunen-Loeve modes per channel in the sample">
      <Integer min="1" max="200" start="10"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="sample_horizon" valueReference="43" causality="parameter" variability="fixed" description="Length of the interval carrying the Karhunen-Loeve basis; 0: the experiment&#x27;s stop time (60 s if none). Beyond it the sample decays as exp(-t/l), which keeps it admissible">
      <Real unit="s" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="force_table" valueReference="50" causality="parameter" variability="fixed" description="CSV force history (columns time, F2..F8, optional run), absolute or relative to the FMU&#x27;s resources folder; empty: the physics model">
      <String start=""/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="table_rel_radius" valueReference="51" causality="parameter" variability="fixed" description="Relative radius of a single-run force table (F_rad = table_rel_radius |F|)">
      <Real unit="1" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="table_periodic" valueReference="52" causality="parameter" variability="fixed" description="Repeat the force table with its own length as period">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="force_model" valueReference="53" causality="parameter" variability="fixed" description="0 (default): section momentum balance, the net load on each section (plug inertia -rho A l a(t) along its axis; pressure and steady flow give none); 1: thrust on one elbow, 2 sin(phi/2)(pA + rho A v^2) along its bisector (the load a clamp at the bend takes, not the net load on a section)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="radius_floor" valueReference="54" causality="parameter" variability="fixed" description="Smallest force radius at every joint: an allowance for what the model leaves out (partly empty end sections, slug impacts; about the weight of the concrete in the 4.25 m tip section, 1.2 kN); 0 = the model's exact range alone">
      <Real unit="N" min="0" start="1000.0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="section_angle[1]" valueReference="101" causality="input" variability="continuous" description="Absolute elevation of boom section 1 (the Boom FMU&#x27;s output; section 1 is the vertical turret)">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="section_angle[2]" valueReference="102" causality="input" variability="continuous" description="Absolute elevation of boom section 2 (the Boom FMU&#x27;s output; section 1 is the vertical turret)">
      <Real unit="deg" start="50.0"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="section_angle[3]" valueReference="103" causality="input" variability="continuous" description="Absolute elevation of boom section 3 (the Boom FMU&#x27;s output; section 1 is the vertical turret)">
      <Real unit="deg" start="20.0"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="section_angle[4]" valueReference="104" causality="input" variability="continuous" description="Absolute elevation of boom section 4 (the Boom FMU&#x27;s output; section 1 is the vertical turret)">
      <Real unit="deg" start="-10.0"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="section_angle[5]" valueReference="105" causality="input" variability="continuous" description="Absolute elevation of boom section 5 (the Boom FMU&#x27;s output; section 1 is the vertical turret)">
      <Real unit="deg" start="-20.0"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="section_angle[6]" valueReference="106" causality="input" variability="continuous" description="Absolute elevation of boom section 6 (the Boom FMU&#x27;s output; section 1 is the vertical turret)">
      <Real unit="deg" start="-45.0"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="section_angle[7]" valueReference="107" causality="input" variability="continuous" description="Absolute elevation of boom section 7 (the Boom FMU&#x27;s output; section 1 is the vertical turret)">
      <Real unit="deg" start="-80.0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="section_angle[8]" valueReference="108" causality="input" variability="continuous" description="Absolute elevation of boom section 8 (the Boom FMU&#x27;s output; section 1 is the vertical turret)">
      <Real unit="deg" start="-115.0"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="F_mid[2]" valueReference="202" causality="output" variability="continuous" initial="calculated" description="Midpoint of the force at joint 2 (N, signed along dir): force_model 0, the plug inertia of the concrete in section 2's pipe along its axis, at the pin of joint 2 ((lower + upper)/2 of its exact range: every load of the box has zero mean over a stroke, the midpoint nearly so); force_model 1, the thrust on the elbow of joint 2">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="F_mid[3]" valueReference="203" causality="output" variability="continuous" initial="calculated" description="Midpoint of the force at joint 3 (N, signed along dir): force_model 0, the plug inertia of the concrete in section 3's pipe along its axis, at the pin of joint 3 ((lower + upper)/2 of its exact range: every load of the box has zero mean over a stroke, the midpoint nearly so); force_model 1, the thrust on the elbow of joint 3">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="F_mid[4]" valueReference="204" causality="output" variability="continuous" initial="calculated" description="Midpoint of the force at joint 4 (N, signed along dir): force_model 0, the plug inertia of the concrete in section 4's pipe along its axis, at the pin of joint 4 ((lower + upper)/2 of its exact range: every load of the box has zero mean over a stroke, the midpoint nearly so); force_model 1, the thrust on the elbow of joint 4">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="F_mid[5]" valueReference="205" causality="output" variability="continuous" initial="calculated" description="Midpoint of the force at joint 5 (N, signed along dir): force_model 0, the plug inertia of the concrete in section 5's pipe along its axis, at the pin of joint 5 ((lower + upper)/2 of its exact range: every load of the box has zero mean over a stroke, the midpoint nearly so); force_model 1, the thrust on the elbow of joint 5">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="F_mid[6]" valueReference="206" causality="output" variability="continuous" initial="calculated" description="Midpoint of the force at joint 6 (N, signed along dir): force_model 0, the plug inertia of the concrete in section 6's pipe along its axis, at the pin of joint 6 ((lower + upper)/2 of its exact range: every load of the box has zero mean over a stroke, the midpoint nearly so); force_model 1, the thrust on the elbow of joint 6">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="F_mid[7]" valueReference="207" causality="output" variability="continuous" initial="calculated" description="Midpoint of the force at joint 7 (N, signed along dir): force_model 0, the plug inertia of the concrete in section 7's pipe along its axis, at the pin of joint 7 ((lower + upper)/2 of its exact range: every load of the box has zero mean over a stroke, the midpoint nearly so); force_model 1, the thrust on the elbow of joint 7">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="F_mid[8]" valueReference="208" causality="output" variability="continuous" initial="calculated" description="Midpoint of the force at joint 8 (N, signed along dir): force_model 0, the plug inertia of the concrete in section 8's pipe along its axis, at the pin of joint 8 ((lower + upper)/2 of its exact range: every load of the box has zero mean over a stroke, the midpoint nearly so); force_model 1, the thrust on the elbow of joint 8">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="F_rad[2]" valueReference="212" causality="output" variability="continuous" initial="calculated" description="Radius of the force interval at joint 2: the exact range over the parameter box, at least radius_floor">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="F_rad[3]" valueReference="213" causality="output" variability="continuous" initial="calculated" description="Radius of the force interval at joint 3: the exact range over the parameter box, at least radius_floor">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="F_rad[4]" valueReference="214" causality="output" variability="continuous" initial="calculated" description="Radius of the force interval at joint 4: the exact range over the parameter box, at least radius_floor">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="F_rad[5]" valueReference="215" causality="output" variability="continuous" initial="calculated" description="Radius of the force interval at joint 5: the exact range over the parameter box, at least radius_floor">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="F_rad[6]" valueReference="216" causality="output" variability="continuous" initial="calculated" description="Radius of the force interval at joint 6: the exact range over the parameter box, at least radius_floor">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="F_rad[7]" valueReference="217" causality="output" variability="continuous" initial="calculated" description="Radius of the force interval at joint 7: the exact range over the parameter box, at least radius_floor">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="F_rad[8]" valueReference="218" causality="output" variability="continuous" initial="calculated" description="Radius of the force interval at joint 8: the exact range over the parameter box, at least radius_floor">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="dir_x[2]" valueReference="222" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the unit force direction at joint 2 (force_model 0: the axis of section 2, along the flow; 1: the elbow's bisector, out of the bend)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="dir_x[3]" valueReference="223" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the unit force direction at joint 3 (force_model 0: the axis of section 3, along the flow; 1: the elbow's bisector, out of the bend)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="dir_x[4]" valueReference="224" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the unit force direction at joint 4 (force_model 0: the axis of section 4, along the flow; 1: the elbow's bisector, out of the bend)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="dir_x[5]" valueReference="225" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the unit force direction at joint 5 (force_model 0: the axis of section 5, along the flow; 1: the elbow's bisector, out of the bend)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="dir_x[6]" valueReference="226" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the unit force direction at joint 6 (force_model 0: the axis of section 6, along the flow; 1: the elbow's bisector, out of the bend)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="dir_x[7]" valueReference="227" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the unit force direction at joint 7 (force_model 0: the axis of section 7, along the flow; 1: the elbow's bisector, out of the bend)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="dir_x[8]" valueReference="228" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the unit force direction at joint 8 (force_model 0: the axis of section 8, along the flow; 1: the elbow's bisector, out of the bend)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="dir_z[2]" valueReference="232" causality="output" variability="continuous" initial="calculated" description="Vertical (up) component of the unit force direction at joint 2">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="dir_z[3]" valueReference="233" causality="output" variability="continuous" initial="calculated" description="Vertical (up) component of the unit force direction at joint 3">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="dir_z[4]" valueReference="234" causality="output" variability="continuous" initial="calculated" description="Vertical (up) component of the unit force direction at joint 4">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="dir_z[5]" valueReference="235" causality="output" variability="continuous" initial="calculated" description="Vertical (up) component of the unit force direction at joint 5">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="dir_z[6]" valueReference="236" causality="output" variability="continuous" initial="calculated" description="Vertical (up) component of the unit force direction at joint 6">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="dir_z[7]" valueReference="237" causality="output" variability="continuous" initial="calculated" description="Vertical (up) component of the unit force direction at joint 7">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="dir_z[8]" valueReference="238" causality="output" variability="continuous" initial="calculated" description="Vertical (up) component of the unit force direction at joint 8">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="F_sample[2]" valueReference="242" causality="output" variability="continuous" initial="calculated" description="One admissible realisation of the force at joint 2">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="F_sample[3]" valueReference="243" causality="output" variability="continuous" initial="calculated" description="One admissible realisation of the force at joint 3">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="F_sample[4]" valueReference="244" causality="output" variability="continuous" initial="calculated" description="One admissible realisation of the force at joint 4">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="F_sample[5]" valueReference="245" causality="output" variability="continuous" initial="calculated" description="One admissible realisation of the force at joint 5">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="F_sample[6]" valueReference="246" causality="output" variability="continuous" initial="calculated" description="One admissible realisation of the force at joint 6">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="F_sample[7]" valueReference="247" causality="output" variability="continuous" initial="calculated" description="One admissible realisation of the force at joint 7">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="F_sample[8]" valueReference="248" causality="output" variability="continuous" initial="calculated" description="One admissible realisation of the force at joint 8">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="Fx_mid[2]" valueReference="252" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the midpoint force at joint 2">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="Fx_mid[3]" valueReference="253" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the midpoint force at joint 3">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="Fx_mid[4]" valueReference="254" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the midpoint force at joint 4">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="Fx_mid[5]" valueReference="255" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the midpoint force at joint 5">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="Fx_mid[6]" valueReference="256" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the midpoint force at joint 6">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="Fx_mid[7]" valueReference="257" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the midpoint force at joint 7">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="Fx_mid[8]" valueReference="258" causality="output" variability="continuous" initial="calculated" description="Horizontal component of the midpoint force at joint 8">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="Fz_mid[2]" valueReference="262" causality="output" variability="continuous" initial="calculated" description="Vertical component of the midpoint force at joint 2">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="Fz_mid[3]" valueReference="263" causality="output" variability="continuous" initial="calculated" description="Vertical component of the midpoint force at joint 3">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="Fz_mid[4]" valueReference="264" causality="output" variability="continuous" initial="calculated" description="Vertical component of the midpoint force at joint 4">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="Fz_mid[5]" valueReference="265" causality="output" variability="continuous" initial="calculated" description="Vertical component of the midpoint force at joint 5">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="Fz_mid[6]" valueReference="266" causality="output" variability="continuous" initial="calculated" description="Vertical component of the midpoint force at joint 6">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="Fz_mid[7]" valueReference="267" causality="output" variability="continuous" initial="calculated" description="Vertical component of the midpoint force at joint 7">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="Fz_mid[8]" valueReference="268" causality="output" variability="continuous" initial="calculated" description="Vertical component of the midpoint force at joint 8">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 94 --><ScalarVariable name="bend_angle[2]" valueReference="272" causality="output" variability="continuous" initial="calculated" description="Change of pipe direction at the bend of joint 2">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 95 --><ScalarVariable name="bend_angle[3]" valueReference="273" causality="output" variability="continuous" initial="calculated" description="Change of pipe direction at the bend of joint 3">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 96 --><ScalarVariable name="bend_angle[4]" valueReference="274" causality="output" variability="continuous" initial="calculated" description="Change of pipe direction at the bend of joint 4">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 97 --><ScalarVariable name="bend_angle[5]" valueReference="275" causality="output" variability="continuous" initial="calculated" description="Change of pipe direction at the bend of joint 5">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 98 --><ScalarVariable name="bend_angle[6]" valueReference="276" causality="output" variability="continuous" initial="calculated" description="Change of pipe direction at the bend of joint 6">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 99 --><ScalarVariable name="bend_angle[7]" valueReference="277" causality="output" variability="continuous" initial="calculated" description="Change of pipe direction at the bend of joint 7">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 100 --><ScalarVariable name="bend_angle[8]" valueReference="278" causality="output" variability="continuous" initial="calculated" description="Change of pipe direction at the bend of joint 8">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 101 --><ScalarVariable name="pressure_mid[2]" valueReference="282" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete pressure at the bend of joint 2">
      <Real unit="MPa"/>
    </ScalarVariable>
    <!-- 102 --><ScalarVariable name="pressure_mid[3]" valueReference="283" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete pressure at the bend of joint 3">
      <Real unit="MPa"/>
    </ScalarVariable>
    <!-- 103 --><ScalarVariable name="pressure_mid[4]" valueReference="284" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete pressure at the bend of joint 4">
      <Real unit="MPa"/>
    </ScalarVariable>
    <!-- 104 --><ScalarVariable name="pressure_mid[5]" valueReference="285" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete pressure at the bend of joint 5">
      <Real unit="MPa"/>
    </ScalarVariable>
    <!-- 105 --><ScalarVariable name="pressure_mid[6]" valueReference="286" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete pressure at the bend of joint 6">
      <Real unit="MPa"/>
    </ScalarVariable>
    <!-- 106 --><ScalarVariable name="pressure_mid[7]" valueReference="287" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete pressure at the bend of joint 7">
      <Real unit="MPa"/>
    </ScalarVariable>
    <!-- 107 --><ScalarVariable name="pressure_mid[8]" valueReference="288" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete pressure at the bend of joint 8">
      <Real unit="MPa"/>
    </ScalarVariable>
    <!-- 108 --><ScalarVariable name="p_outlet_mid" valueReference="290" causality="output" variability="continuous" initial="calculated" description="Midpoint of the pump outlet pressure, with the changeover pulsation">
      <Real unit="MPa"/>
    </ScalarVariable>
    <!-- 109 --><ScalarVariable name="flow_mid" valueReference="291" causality="output" variability="continuous" initial="calculated" description="Midpoint of the instantaneous flow rate, with the changeover stall">
      <Real unit="m3/h"/>
    </ScalarVariable>
    <!-- 110 --><ScalarVariable name="sample_norm" valueReference="292" causality="output" variability="continuous" initial="calculated" description="u^T P^-1 u of the sample history so far on the communication grid (admissible: &lt;= 1)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 111 --><ScalarVariable name="accel_mid" valueReference="293" causality="output" variability="continuous" initial="calculated" description="Midpoint of the concrete's acceleration along the pipe from the flow pulsation (mean flow / pipe area x d(flow factor)/dt)">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
