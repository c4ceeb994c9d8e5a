<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from modelDescription/Boom.xml for 4 sections by scripts/section_descriptions.py: edit that file, not this one -->
<fmiModelDescription fmiVersion="2.0" modelName="Boom" guid="{c3c5794e-b579-5992-bfb1-64a19fcccb25}"
  description="Four-section concrete pump truck boom (planar D-H chain, M theta'' + C theta' + K theta = J^T F), Newmark-beta, with exact upper and lower response bounds over an interval process of pipe-bend forces"
  author="boomsim" version="0.1.0" generationTool="boomsim fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Boom" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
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
    <Category name="logCalls" description="Every fmi2 function call (debug logging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="m[1]" valueReference="1" causality="parameter" variability="fixed" description="Mass of rod 1 (Table 1/2 of the paper)">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="m[2]" valueReference="2" causality="parameter" variability="fixed" description="Mass of rod 2 (Table 1/2 of the paper)">
      <Real unit="kg" start="3352.785"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="m[3]" valueReference="3" causality="parameter" variability="fixed" description="Mass of rod 3 (Table 1/2 of the paper)">
      <Real unit="kg" start="2241.339"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="m[4]" valueReference="4" causality="parameter" variability="fixed" description="Mass of rod 4 (Table 1/2 of the paper)">
      <Real unit="kg" start="1457.113"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="m[5]" valueReference="5" causality="parameter" variability="fixed" description="Mass of rod 5 (Table 1/2 of the paper)">
      <Real unit="kg" start="1144.211"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="l[1]" valueReference="11" causality="parameter" variability="fixed" description="Length of rod 1 (Table 1; D-H link length a)">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="l[2]" valueReference="12" causality="parameter" variability="fixed" description="Length of rod 2 (Table 1; D-H link length a)">
      <Real unit="m" start="11.85"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="l[3]" valueReference="13" causality="parameter" variability="fixed" description="Length of rod 3 (Table 1; D-H link length a)">
      <Real unit="m" start="9.25"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="l[4]" valueReference="14" causality="parameter" variability="fixed" description="Length of rod 4 (Table 1; D-H link length a)">
      <Real unit="m" start="9"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="l[5]" valueReference="15" causality="parameter" variability="fixed" description="Length of rod 5 (Table 1; D-H link length a)">
      <Real unit="m" start="11.635"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="k[1]" valueReference="21" causality="parameter" variability="fixed" description="Stiffness of joint 1: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="551.25"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="k[2]" valueReference="22" causality="parameter" variability="fixed" description="Stiffness of joint 2: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="15735500.0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="k[3]" valueReference="23" causality="parameter" variability="fixed" description="Stiffness of joint 3: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="29246800.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="k[4]" valueReference="24" causality="parameter" variability="fixed" description="Stiffness of joint 4: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="46476700.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="k[5]" valueReference="25" causality="parameter" variability="fixed" description="Stiffness of joint 5: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="51541595.0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="c[1]" valueReference="31" causality="parameter" variability="fixed" description="Damping of joint 1 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="c[2]" valueReference="32" causality="parameter" variability="fixed" description="Damping of joint 2 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="88000.0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="c[3]" valueReference="33" causality="parameter" variability="fixed" description="Damping of joint 3 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="30000.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="c[4]" valueReference="34" causality="parameter" variability="fixed" description="Damping of joint 4 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="20000.0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="c[5]" valueReference="35" causality="parameter" variability="fixed" description="Damping of joint 5 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="29000.0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="d1" valueReference="40" causality="parameter" variability="fixed" description="Turntable radius for I1 = 1/2 m1 d1^2 (1.05 m reproduces the printed k1 = 0.55125; joint 1 is disregarded, so it does not affect the response)">
      <Real unit="m" start="1.05"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="pose[1]" valueReference="41" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 1 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="pose[2]" valueReference="42" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 2 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="50"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="pose[3]" valueReference="43" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 3 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-30"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="pose[4]" valueReference="44" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 4 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-30"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="pose[5]" valueReference="45" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 5 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-10"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="pose_lower[1]" valueReference="180" causality="parameter" variability="fixed" description="Lower end of joint 1's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-180.0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="pose_lower[2]" valueReference="181" causality="parameter" variability="fixed" description="Lower end of joint 2's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="10.0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="pose_lower[3]" valueReference="182" causality="parameter" variability="fixed" description="Lower end of joint 3's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="pose_lower[4]" valueReference="183" causality="parameter" variability="fixed" description="Lower end of joint 4's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="pose_lower[5]" valueReference="184" causality="parameter" variability="fixed" description="Lower end of joint 5's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="pose_upper[1]" valueReference="190" causality="parameter" variability="fixed" description="Upper end of joint 1's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="pose_upper[2]" valueReference="191" causality="parameter" variability="fixed" description="Upper end of joint 2's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="85.0"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="pose_upper[3]" valueReference="192" causality="parameter" variability="fixed" description="Upper end of joint 3's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="pose_upper[4]" valueReference="193" causality="parameter" variability="fixed" description="Upper end of joint 4's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="pose_upper[5]" valueReference="194" causality="parameter" variability="fixed" description="Upper end of joint 5's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="beta" valueReference="50" causality="parameter" variability="fixed" description="Newmark beta (1/4: average acceleration, unconditionally stable)">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="gamma" valueReference="51" causality="parameter" variability="fixed" description="Newmark gamma (1/2: second order, no numerical damping)">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="h_internal" valueReference="52" causality="parameter" variability="fixed" description="Largest internal integration step; each communication step is split into equal sub-steps no longer than this">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="corr_time" valueReference="53" causality="parameter" variability="fixed" description="Correlation time l of the force interval process, rho(t) = exp(-|t|/l)">
      <Real unit="s" start="2.0"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="corr_cross" valueReference="54" causality="parameter" variability="fixed" description="Uniform correlation coefficient between the four force channels (joint coupling only), in [-0.3333333333333333, 1]">
      <Real unit="1" min="-0.3333333333333333" max="1" start="0.0"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="mass_model" valueReference="60" causality="parameter" variability="fixed" description="1 (default): consistent mass matrix of the planar chain about the pose, distal sections included; 0: the paper's diagonal inertia (I1 = 1/2 m d^2, Ij = 1/3 m l^2), which leaves out the distal sections' mass">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="coupling" valueReference="61" causality="parameter" variability="fixed" description="0: one joint ellipsoid over all four channels (the paper); 1: an independent ellipsoid per channel (half-widths add)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="bounds_enabled" valueReference="62" causality="parameter" variability="fixed" description="Compute the exact interval bounds (off for sample-only Monte Carlo instances)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="allow_conditional_stability" valueReference="63" causality="parameter" variability="fixed" description="Accept Newmark parameters outside unconditional stability (gamma &lt; 1/2 or beta &lt; gamma/2)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="line_mass" valueReference="64" causality="parameter" variability="fixed" description="Mass of the concrete in the delivery line per metre of every section 2..5, added along each section (default: full DN125 line at 2400 kg/m3, rho pi d^2/4; 0 = empty line)">
      <Real unit="kg/m" min="0" start="29.45243112740431"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="gravity_stiffness" valueReference="65" causality="parameter" variability="fixed" description="Include the geometric stiffness of gravity about the pose, K_g = diag(-g sin(phi_k) l_k (m_k/2 + sum of distal masses)); the pose is the loaded equilibrium (the cylinders hold the static load)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="validity_limit" valueReference="66" causality="parameter" variability="fixed" description="Largest rotation (absolute value of any rotation bound of rods 2..5) for which the linear model is taken as valid; beyond it the FMU warns once and the output valid becomes false">
      <Real unit="deg" start="5.0"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="damping_model" valueReference="67" causality="parameter" variability="fixed" description="0 (default): joint dampers c[2..5], the chain of Table 3 read with the text (first mode 0.37 %); 1: mass-proportional damping C = alpha M (paper section 2, alpha typically 0.01 to 10 1/s), alpha from damping_alpha or from damping_ratio_target">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="damping_alpha" valueReference="68" causality="parameter" variability="fixed" description="alpha of C = alpha M (damping_model = 1), used when damping_ratio_target is 0; every mode n then has the damping ratio alpha / (2 omega_n)">
      <Real unit="1/s" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="damping_ratio_target" valueReference="69" causality="parameter" variability="fixed" description="The first mode's damping ratio that sets alpha of C = alpha M (damping_model = 1): alpha = 2 zeta omega_1 with omega_1 the first undamped natural frequency at the pose (rad/s); 0: use damping_alpha. Must be below 1">
      <Real unit="1" min="0" max="1" start="0.0"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="stiffness_scale_lower" valueReference="150" causality="parameter" variability="fixed" description="Common scale of the joint stiffnesses k[2..5], lower end of its range (the structure box, typical not measured: +-10 %; equal ends: known). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="0.9"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="stiffness_scale_upper" valueReference="151" causality="parameter" variability="fixed" description="Common scale of the joint stiffnesses k[2..5], upper end of its range (the structure box, typical not measured: +-10 %; equal ends: known). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.1"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="k_scale_lower[1]" valueReference="152" causality="parameter" variability="fixed" description="Scale of joint 1's stiffness k[1] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="k_scale_lower[2]" valueReference="153" causality="parameter" variability="fixed" description="Scale of joint 2's stiffness k[2] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="k_scale_lower[3]" valueReference="154" causality="parameter" variability="fixed" description="Scale of joint 3's stiffness k[3] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="k_scale_lower[4]" valueReference="155" causality="parameter" variability="fixed" description="Scale of joint 4's stiffness k[4] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="k_scale_lower[5]" valueReference="156" causality="parameter" variability="fixed" description="Scale of joint 5's stiffness k[5] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="k_scale_upper[1]" valueReference="162" causality="parameter" variability="fixed" description="Scale of joint 1's stiffness k[1] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="k_scale_upper[2]" valueReference="163" causality="parameter" variability="fixed" description="Scale of joint 2's stiffness k[2] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="k_scale_upper[3]" valueReference="164" causality="parameter" variability="fixed" description="Scale of joint 3's stiffness k[3] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="k_scale_upper[4]" valueReference="165" causality="parameter" variability="fixed" description="Scale of joint 4's stiffness k[4] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="k_scale_upper[5]" valueReference="166" causality="parameter" variability="fixed" description="Scale of joint 5's stiffness k[5] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="damping_scale_lower" valueReference="170" causality="parameter" variability="fixed" description="Scale of the damping (the joint dampers c[2..5], or alpha of C = alpha M), lower end of its range (typical, not measured: 0.5 to 2; its lower end must leave every mode damped). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="0.5"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="damping_scale_upper" valueReference="171" causality="parameter" variability="fixed" description="Scale of the damping (the joint dampers c[2..5], or alpha of C = alpha M), upper end of its range (typical, not measured: 0.5 to 2; its lower end must leave every mode damped). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="2.0"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="line_density_lower" valueReference="172" causality="parameter" variability="fixed" description="Density of the concrete in the filled line, lower end of its range; line_mass is taken at the range's midpoint and scales with the density (in boomsim study: the PipelineForce's density range, which it must equal). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="kg/m3" min="0" start="2350.0"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="line_density_upper" valueReference="173" causality="parameter" variability="fixed" description="Density of the concrete in the filled line, upper end of its range; line_mass is taken at the range's midpoint and scales with the density (in boomsim study: the PipelineForce's density range, which it must equal). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="kg/m3" min="0" start="2450.0"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="mode_frequency[1]" valueReference="71" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 1 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="mode_frequency[2]" valueReference="72" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 2 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="mode_frequency[3]" valueReference="73" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 3 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="mode_frequency[4]" valueReference="74" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 4 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="mode_damping[1]" valueReference="81" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 1 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="mode_damping[2]" valueReference="82" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 2 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="mode_damping[3]" valueReference="83" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 3 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="mode_damping[4]" valueReference="84" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 4 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="stiffness_min_eigenvalue" valueReference="90" causality="calculatedParameter" variability="fixed" initial="calculated" description="Smallest eigenvalue of the stiffness matrix K + K_g about the pose (must be positive: the boom holds the pose)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="damping_alpha_used" valueReference="91" causality="calculatedParameter" variability="fixed" initial="calculated" description="alpha of C = alpha M in use (1/s): damping_alpha, or the value damping_ratio_target gives; 0 with joint dampers (damping_model = 0)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="F_mid[2]" valueReference="102" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 2">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="F_mid[3]" valueReference="103" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 3">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="F_mid[4]" valueReference="104" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 4">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="F_mid[5]" valueReference="105" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 5">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="F_rad[2]" valueReference="112" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 2">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="F_rad[3]" valueReference="113" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 3">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="F_rad[4]" valueReference="114" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 4">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="F_rad[5]" valueReference="115" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 5">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="dir_x[2]" valueReference="122" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 2">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="dir_x[3]" valueReference="123" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 3">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="dir_x[4]" valueReference="124" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 4">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="dir_x[5]" valueReference="125" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 5">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="dir_z[2]" valueReference="132" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 2">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="dir_z[3]" valueReference="133" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 3">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="dir_z[4]" valueReference="134" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 4">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="dir_z[5]" valueReference="135" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 5">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 94 --><ScalarVariable name="F_sample[2]" valueReference="142" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 2 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 95 --><ScalarVariable name="F_sample[3]" valueReference="143" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 3 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 96 --><ScalarVariable name="F_sample[4]" valueReference="144" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 4 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 97 --><ScalarVariable name="F_sample[5]" valueReference="145" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 5 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 98 --><ScalarVariable name="theta_mid[1]" valueReference="201" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 1 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 99 --><ScalarVariable name="theta_mid[2]" valueReference="202" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 2 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 100 --><ScalarVariable name="theta_mid[3]" valueReference="203" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 3 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 101 --><ScalarVariable name="theta_mid[4]" valueReference="204" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 4 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 102 --><ScalarVariable name="theta_mid[5]" valueReference="205" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 5 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 103 --><ScalarVariable name="theta_lower[1]" valueReference="211" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 1">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 104 --><ScalarVariable name="theta_lower[2]" valueReference="212" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 2">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 105 --><ScalarVariable name="theta_lower[3]" valueReference="213" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 3">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 106 --><ScalarVariable name="theta_lower[4]" valueReference="214" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 4">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 107 --><ScalarVariable name="theta_lower[5]" valueReference="215" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 5">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 108 --><ScalarVariable name="theta_upper[1]" valueReference="221" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 1">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 109 --><ScalarVariable name="theta_upper[2]" valueReference="222" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 2">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 110 --><ScalarVariable name="theta_upper[3]" valueReference="223" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 3">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 111 --><ScalarVariable name="theta_upper[4]" valueReference="224" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 4">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 112 --><ScalarVariable name="theta_upper[5]" valueReference="225" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 5">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 113 --><ScalarVariable name="theta_sample[1]" valueReference="231" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 1 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 114 --><ScalarVariable name="theta_sample[2]" valueReference="232" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 2 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 115 --><ScalarVariable name="theta_sample[3]" valueReference="233" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 3 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 116 --><ScalarVariable name="theta_sample[4]" valueReference="234" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 4 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 117 --><ScalarVariable name="theta_sample[5]" valueReference="235" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 5 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 118 --><ScalarVariable name="offset_mid[1]" valueReference="241" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 1, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 119 --><ScalarVariable name="offset_mid[2]" valueReference="242" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 2, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 120 --><ScalarVariable name="offset_mid[3]" valueReference="243" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 3, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 121 --><ScalarVariable name="offset_mid[4]" valueReference="244" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 4, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 122 --><ScalarVariable name="offset_mid[5]" valueReference="245" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 5, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 123 --><ScalarVariable name="offset_lower[1]" valueReference="251" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 1, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 124 --><ScalarVariable name="offset_lower[2]" valueReference="252" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 2, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 125 --><ScalarVariable name="offset_lower[3]" valueReference="253" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 3, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 --><ScalarVariable name="offset_lower[4]" valueReference="254" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 4, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 127 --><ScalarVariable name="offset_lower[5]" valueReference="255" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 5, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 128 --><ScalarVariable name="offset_upper[1]" valueReference="261" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 1, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 129 --><ScalarVariable name="offset_upper[2]" valueReference="262" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 2, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 130 --><ScalarVariable name="offset_upper[3]" valueReference="263" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 3, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 131 --><ScalarVariable name="offset_upper[4]" valueReference="264" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 4, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 132 --><ScalarVariable name="offset_upper[5]" valueReference="265" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 5, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 133 --><ScalarVariable name="offset_sample[1]" valueReference="271" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 1 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 134 --><ScalarVariable name="offset_sample[2]" valueReference="272" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 2 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 135 --><ScalarVariable name="offset_sample[3]" valueReference="273" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 3 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 136 --><ScalarVariable name="offset_sample[4]" valueReference="274" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 4 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 137 --><ScalarVariable name="offset_sample[5]" valueReference="275" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 5 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 138 --><ScalarVariable name="tip_mid" valueReference="280" causality="output" variability="continuous" initial="calculated" description="Vertical displacement of the boom tip (linearised kinematics) under the midpoint force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 139 --><ScalarVariable name="tip_lower" valueReference="281" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the vertical tip displacement">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 140 --><ScalarVariable name="tip_upper" valueReference="282" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the vertical tip displacement">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 141 --><ScalarVariable name="tip_sample" valueReference="283" causality="output" variability="continuous" initial="calculated" description="Vertical tip displacement under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 142 --><ScalarVariable name="section_angle[1]" valueReference="291" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 1 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 143 --><ScalarVariable name="section_angle[2]" valueReference="292" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 2 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 144 --><ScalarVariable name="section_angle[3]" valueReference="293" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 3 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 145 --><ScalarVariable name="section_angle[4]" valueReference="294" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 4 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 146 --><ScalarVariable name="section_angle[5]" valueReference="295" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 5 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 147 --><ScalarVariable name="valid" valueReference="300" causality="output" variability="discrete" initial="calculated" description="True while every rotation bound of rods 2..5 has stayed within +-validity_limit since the start (the linear model is in its range); false from the first step that left it">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
