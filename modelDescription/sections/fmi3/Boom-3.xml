<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from modelDescription/sections/Boom-3.xml by scripts/fmi3_description.py; do not edit: edit the FMI 2.0 file and regenerate. -->
<fmiModelDescription fmiVersion="3.0" modelName="Boom" instantiationToken="{b8854766-6581-5527-b61c-75e2a5c9efdd}"
  description="Three-section concrete pump truck boom (planar D-H chain, M theta'' + C theta' + K theta = J^T F), Newmark-beta, with exact upper and lower response bounds over an interval process of pipe-bend forces"
  author="boomsim" version="0.1.0" generationTool="boomsim fmi3-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Boom" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="false" providesDirectionalDerivatives="false" canHandleVariableCommunicationStepSize="true" providesAdjointDerivatives="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.017453292519943295"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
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
    <Float64 name="m" valueReference="1" causality="parameter" variability="fixed" description="Mass of rod k (Table 1/2 of the paper) (k = 1…4)" unit="kg" start="1 3352.785 2241.339 1457.113">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="l" valueReference="11" causality="parameter" variability="fixed" description="Length of rod k (Table 1; D-H link length a) (k = 1…4)" unit="m" start="1 11.85 9.25 9">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="k" valueReference="21" causality="parameter" variability="fixed" description="Stiffness of joint k: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded) (k = 1…4)" unit="N.m/rad" min="0" start="551.25 15735500.0 29246800.0 46476700.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="c" valueReference="31" causality="parameter" variability="fixed" description="Damping of joint k (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded) (k = 1…4)" unit="N.m.s/rad" min="0" start="0 88000.0 30000.0 20000.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="d1" valueReference="40" causality="parameter" variability="fixed" description="Turntable radius for I1 = 1/2 m1 d1^2 (1.05 m reproduces the printed k1 = 0.55125; joint 1 is disregarded, so it does not affect the response)" unit="m" start="1.05"/>
    <Float64 name="pose" valueReference="41" causality="parameter" variability="fixed" description="Working pose: D-H joint angle k (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates (k = 1…4)" unit="deg" start="0 50 -30 -30">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="pose_lower" valueReference="180" causality="parameter" variability="fixed" description="Lower end of joint k's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way) (k = 1…4)" unit="deg" start="-180.0 10.0 -90.0 -90.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="pose_upper" valueReference="190" causality="parameter" variability="fixed" description="Upper end of joint k's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way) (k = 1…4)" unit="deg" start="180.0 85.0 30.0 30.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="beta" valueReference="50" causality="parameter" variability="fixed" description="Newmark beta (1/4: average acceleration, unconditionally stable)" unit="1" start="0.25"/>
    <Float64 name="gamma" valueReference="51" causality="parameter" variability="fixed" description="Newmark gamma (1/2: second order, no numerical damping)" unit="1" start="0.5"/>
    <Float64 name="h_internal" valueReference="52" causality="parameter" variability="fixed" description="Largest internal integration step; each communication step is split into equal sub-steps no longer than this" unit="s" start="0.001"/>
    <Float64 name="corr_time" valueReference="53" causality="parameter" variability="fixed" description="Correlation time l of the force interval process, rho(t) = exp(-|t|/l)" unit="s" start="2.0"/>
    <Float64 name="corr_cross" valueReference="54" causality="parameter" variability="fixed" description="Uniform correlation coefficient between the three force channels (joint coupling only), in [-0.5, 1]" unit="1" min="-0.5" max="1" start="0.0"/>
    <Int32 name="mass_model" valueReference="60" causality="parameter" variability="fixed" description="1 (default): consistent mass matrix of the planar chain about the pose, distal sections included; 0: the paper's diagonal inertia (I1 = 1/2 m d^2, Ij = 1/3 m l^2), which leaves out the distal sections' mass" min="0" max="1" start="1"/>
    <Int32 name="coupling" valueReference="61" causality="parameter" variability="fixed" description="0: one joint ellipsoid over all three channels (the paper); 1: an independent ellipsoid per channel (half-widths add)" min="0" max="1" start="0"/>
    <Boolean name="bounds_enabled" valueReference="62" causality="parameter" variability="fixed" description="Compute the exact interval bounds (off for sample-only Monte Carlo instances)" start="true"/>
    <Boolean name="allow_conditional_stability" valueReference="63" causality="parameter" variability="fixed" description="Accept Newmark parameters outside unconditional stability (gamma &lt; 1/2 or beta &lt; gamma/2)" start="false"/>
    <Float64 name="line_mass" valueReference="64" causality="parameter" variability="fixed" description="Mass of the concrete in the delivery line per metre of every section 2..4, added along each section (default: full DN125 line at 2400 kg/m3, rho pi d^2/4; 0 = empty line)" unit="kg/m" min="0" start="29.45243112740431"/>
    <Boolean name="gravity_stiffness" valueReference="65" causality="parameter" variability="fixed" description="Include the geometric stiffness of gravity about the pose, K_g = diag(-g sin(phi_k) l_k (m_k/2 + sum of distal masses)); the pose is the loaded equilibrium (the cylinders hold the static load)" start="true"/>
    <Float64 name="validity_limit" valueReference="66" causality="parameter" variability="fixed" description="Largest rotation (absolute value of any rotation bound of rods 2..4) for which the linear model is taken as valid; beyond it the FMU warns once and the output valid becomes false" unit="deg" start="5.0"/>
    <Int32 name="damping_model" valueReference="67" causality="parameter" variability="fixed" description="0 (default): joint dampers c[2..4], the chain of Table 3 read with the text (first mode 0.37 %); 1: mass-proportional damping C = alpha M (paper section 2, alpha typically 0.01 to 10 1/s), alpha from damping_alpha or from damping_ratio_target" min="0" max="1" start="0"/>
    <Float64 name="damping_alpha" valueReference="68" causality="parameter" variability="fixed" description="alpha of C = alpha M (damping_model = 1), used when damping_ratio_target is 0; every mode n then has the damping ratio alpha / (2 omega_n)" unit="1/s" min="0" start="0.0"/>
    <Float64 name="damping_ratio_target" valueReference="69" causality="parameter" variability="fixed" description="The first mode's damping ratio that sets alpha of C = alpha M (damping_model = 1): alpha = 2 zeta omega_1 with omega_1 the first undamped natural frequency at the pose (rad/s); 0: use damping_alpha. Must be below 1" unit="1" min="0" max="1" start="0.0"/>
    <Float64 name="stiffness_scale_lower" valueReference="150" causality="parameter" variability="fixed" description="Common scale of the joint stiffnesses k[2..4], lower end of its range (the structure box, typical not measured: +-10 %; equal ends: known). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them." unit="1" min="0" start="0.9"/>
    <Float64 name="stiffness_scale_upper" valueReference="151" causality="parameter" variability="fixed" description="Common scale of the joint stiffnesses k[2..4], upper end of its range (the structure box, typical not measured: +-10 %; equal ends: known). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them." unit="1" min="0" start="1.1"/>
    <Float64 name="k_scale_lower" valueReference="152" causality="parameter" variability="fixed" description="Scale of joint k's stiffness k[k] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them. (k = 1…4)" unit="1" min="0" start="1.0 1.0 1.0 1.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="k_scale_upper" valueReference="162" causality="parameter" variability="fixed" description="Scale of joint k's stiffness k[k] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them. (k = 1…4)" unit="1" min="0" start="1.0 1.0 1.0 1.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="damping_scale_lower" valueReference="170" causality="parameter" variability="fixed" description="Scale of the damping (the joint dampers c[2..4], or alpha of C = alpha M), lower end of its range (typical, not measured: 0.5 to 2; its lower end must leave every mode damped). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them." unit="1" min="0" start="0.5"/>
    <Float64 name="damping_scale_upper" valueReference="171" causality="parameter" variability="fixed" description="Scale of the damping (the joint dampers c[2..4], or alpha of C = alpha M), upper end of its range (typical, not measured: 0.5 to 2; its lower end must leave every mode damped). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them." unit="1" min="0" start="2.0"/>
    <Float64 name="line_density_lower" valueReference="172" causality="parameter" variability="fixed" description="Density of the concrete in the filled line, lower end of its range; line_mass is taken at the range's midpoint and scales with the density (in boomsim study: the PipelineForce's density range, which it must equal). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them." unit="kg/m3" min="0" start="2350.0"/>
    <Float64 name="line_density_upper" valueReference="173" causality="parameter" variability="fixed" description="Density of the concrete in the filled line, upper end of its range; line_mass is taken at the range's midpoint and scales with the density (in boomsim study: the PipelineForce's density range, which it must equal). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them." unit="kg/m3" min="0" start="2450.0"/>
    <Float64 name="mode_frequency" valueReference="71" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode k at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order (k = 1…3)" unit="Hz">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="mode_damping" valueReference="81" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode k at the pose: -Re(lambda)/|lambda| (k = 1…3)" unit="1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="stiffness_min_eigenvalue" valueReference="90" causality="calculatedParameter" variability="fixed" initial="calculated" description="Smallest eigenvalue of the stiffness matrix K + K_g about the pose (must be positive: the boom holds the pose)" unit="N.m/rad"/>
    <Float64 name="damping_alpha_used" valueReference="91" causality="calculatedParameter" variability="fixed" initial="calculated" description="alpha of C = alpha M in use (1/s): damping_alpha, or the value damping_ratio_target gives; 0 with joint dampers (damping_model = 0)" unit="1/s"/>
    <Float64 name="F_mid" valueReference="102" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint k (element i = 1…3 is k = 2…4)" unit="N" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_rad" valueReference="112" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint k (element i = 1…3 is k = 2…4)" unit="N" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dir_x" valueReference="122" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint k (element i = 1…3 is k = 2…4)" unit="1" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dir_z" valueReference="132" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint k (element i = 1…3 is k = 2…4)" unit="1" start="1.0 1.0 1.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_sample" valueReference="142" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint k (Monte Carlo) (element i = 1…3 is k = 2…4)" unit="N" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="theta_mid" valueReference="201" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod k (absolute rotation about the pose) under the midpoint force (k = 1…4)" unit="deg">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="theta_lower" valueReference="211" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod k (k = 1…4)" unit="deg">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="theta_upper" valueReference="221" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod k (k = 1…4)" unit="deg">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="theta_sample" valueReference="231" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod k under the sample force (k = 1…4)" unit="deg">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="offset_mid" valueReference="241" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod k, l_i sin(theta_mid_i) (paper eq. 28) (k = 1…4)" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="offset_lower" valueReference="251" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod k, l_i sin(theta_lower_i) (k = 1…4)" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="offset_upper" valueReference="261" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod k, l_i sin(theta_upper_i) (k = 1…4)" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="offset_sample" valueReference="271" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod k under the sample force (k = 1…4)" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="tip_mid" valueReference="280" causality="output" variability="continuous" initial="calculated" description="Vertical displacement of the boom tip (linearised kinematics) under the midpoint force" unit="m"/>
    <Float64 name="tip_lower" valueReference="281" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the vertical tip displacement" unit="m"/>
    <Float64 name="tip_upper" valueReference="282" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the vertical tip displacement" unit="m"/>
    <Float64 name="tip_sample" valueReference="283" causality="output" variability="continuous" initial="calculated" description="Vertical tip displacement under the sample force" unit="m"/>
    <Float64 name="section_angle" valueReference="291" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section k (pose plus theta_mid; the turret, index 1, is vertical: 90 deg) (k = 1…4)" unit="deg">
      <Dimension start="4"/>
    </Float64>
    <Boolean name="valid" valueReference="300" causality="output" variability="discrete" initial="calculated" description="True while every rotation bound of rods 2..4 has stayed within +-validity_limit since the start (the linear model is in its range); false from the first step that left it"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="221" dependencies=""/>
    <Output valueReference="231" dependencies=""/>
    <Output valueReference="241" dependencies=""/>
    <Output valueReference="251" dependencies=""/>
    <Output valueReference="261" dependencies=""/>
    <Output valueReference="271" dependencies=""/>
    <Output valueReference="280" dependencies=""/>
    <Output valueReference="281" dependencies=""/>
    <Output valueReference="282" dependencies=""/>
    <Output valueReference="283" dependencies=""/>
    <Output valueReference="291" dependencies=""/>
    <Output valueReference="300" dependencies=""/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="261"/>
    <InitialUnknown valueReference="271"/>
    <InitialUnknown valueReference="280"/>
    <InitialUnknown valueReference="281"/>
    <InitialUnknown valueReference="282"/>
    <InitialUnknown valueReference="283"/>
    <InitialUnknown valueReference="291"/>
    <InitialUnknown valueReference="300"/>
  </ModelStructure>
</fmiModelDescription>
