<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from modelDescription/Boom.xml for 7 sections by scripts/section_descriptions.py: edit that file, not this one -->
<fmiModelDescription fmiVersion="2.0" modelName="Boom" guid="{642f0a43-02d3-5a85-bc25-df7d22d49f8c}"
  description="Seven-section concrete pump truck boom (planar D-H chain, M theta'' + C theta' + K theta = J^T F), Newmark-beta, with exact upper and lower response bounds over an interval process of pipe-bend forces"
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
    <!-- 6 --><ScalarVariable name="m[6]" valueReference="6" causality="parameter" variability="fixed" description="Mass of rod 6 (Table 1/2 of the paper)">
      <Real unit="kg" start="457.417"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="m[7]" valueReference="7" causality="parameter" variability="fixed" description="Mass of rod 7 (Table 1/2 of the paper)">
      <Real unit="kg" start="207.387"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="m[8]" valueReference="8" causality="parameter" variability="fixed" description="Mass of rod 8 (Table 1/2 of the paper)">
      <Real unit="kg" start="207.387"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="l[1]" valueReference="11" causality="parameter" variability="fixed" description="Length of rod 1 (Table 1; D-H link length a)">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="l[2]" valueReference="12" causality="parameter" variability="fixed" description="Length of rod 2 (Table 1; D-H link length a)">
      <Real unit="m" start="11.85"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="l[3]" valueReference="13" causality="parameter" variability="fixed" description="Length of rod 3 (Table 1; D-H link length a)">
      <Real unit="m" start="9.25"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="l[4]" valueReference="14" causality="parameter" variability="fixed" description="Length of rod 4 (Table 1; D-H link length a)">
      <Real unit="m" start="9"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="l[5]" valueReference="15" causality="parameter" variability="fixed" description="Length of rod 5 (Table 1; D-H link length a)">
      <Real unit="m" start="11.635"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="l[6]" valueReference="16" causality="parameter" variability="fixed" description="Length of rod 6 (Table 1; D-H link length a)">
      <Real unit="m" start="7.31"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="l[7]" valueReference="17" causality="parameter" variability="fixed" description="Length of rod 7 (Table 1; D-H link length a)">
      <Real unit="m" start="4.25"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="l[8]" valueReference="18" causality="parameter" variability="fixed" description="Length of rod 8 (Table 1; D-H link length a)">
      <Real unit="m" start="4.25"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="k[1]" valueReference="21" causality="parameter" variability="fixed" description="Stiffness of joint 1: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="551.25"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="k[2]" valueReference="22" causality="parameter" variability="fixed" description="Stiffness of joint 2: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="15735500.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="k[3]" valueReference="23" causality="parameter" variability="fixed" description="Stiffness of joint 3: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="29246800.0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="k[4]" valueReference="24" causality="parameter" variability="fixed" description="Stiffness of joint 4: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="46476700.0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="k[5]" valueReference="25" causality="parameter" variability="fixed" description="Stiffness of joint 5: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="51541595.0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="k[6]" valueReference="26" causality="parameter" variability="fixed" description="Stiffness of joint 6: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="8147526.0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="k[7]" valueReference="27" causality="parameter" variability="fixed" description="Stiffness of joint 7: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="1248642.0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="k[8]" valueReference="28" causality="parameter" variability="fixed" description="Stiffness of joint 8: Table 4 read with the text and in kN.m/rad (printed value x 1000; read as N.m/rad the boom cannot hold its own weight); k[1] is unused (the slewing joint is disregarded)">
      <Real unit="N.m/rad" min="0" start="1248642.0"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="c[1]" valueReference="31" causality="parameter" variability="fixed" description="Damping of joint 1 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="c[2]" valueReference="32" causality="parameter" variability="fixed" description="Damping of joint 2 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="88000.0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="c[3]" valueReference="33" causality="parameter" variability="fixed" description="Damping of joint 3 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="30000.0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="c[4]" valueReference="34" causality="parameter" variability="fixed" description="Damping of joint 4 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="20000.0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="c[5]" valueReference="35" causality="parameter" variability="fixed" description="Damping of joint 5 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="29000.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="c[6]" valueReference="36" causality="parameter" variability="fixed" description="Damping of joint 6 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="3000.0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="c[7]" valueReference="37" causality="parameter" variability="fixed" description="Damping of joint 7 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="1500.0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="c[8]" valueReference="38" causality="parameter" variability="fixed" description="Damping of joint 8 (Table 3 read with the text; c[1] is unused: the slewing joint is disregarded)">
      <Real unit="N.m.s/rad" min="0" start="1500.0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="d1" valueReference="40" causality="parameter" variability="fixed" description="Turntable radius for I1 = 1/2 m1 d1^2 (1.05 m reproduces the printed k1 = 0.55125; joint 1 is disregarded, so it does not affect the response)">
      <Real unit="m" start="1.05"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="pose[1]" valueReference="41" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 1 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="pose[2]" valueReference="42" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 2 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="50"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="pose[3]" valueReference="43" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 3 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-30"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="pose[4]" valueReference="44" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 4 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-30"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="pose[5]" valueReference="45" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 5 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-10"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="pose[6]" valueReference="46" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 6 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-25"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="pose[7]" valueReference="47" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 7 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-35"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="pose[8]" valueReference="48" causality="parameter" variability="fixed" description="Working pose: D-H joint angle 8 (relative to the previous section; pose[1] is the slew angle) about which the boom vibrates">
      <Real unit="deg" start="-35"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="pose_lower[1]" valueReference="180" causality="parameter" variability="fixed" description="Lower end of joint 1's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-180.0"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="pose_lower[2]" valueReference="181" causality="parameter" variability="fixed" description="Lower end of joint 2's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="10.0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="pose_lower[3]" valueReference="182" causality="parameter" variability="fixed" description="Lower end of joint 3's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="pose_lower[4]" valueReference="183" causality="parameter" variability="fixed" description="Lower end of joint 4's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="pose_lower[5]" valueReference="184" causality="parameter" variability="fixed" description="Lower end of joint 5's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="pose_lower[6]" valueReference="185" causality="parameter" variability="fixed" description="Lower end of joint 6's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="pose_lower[7]" valueReference="186" causality="parameter" variability="fixed" description="Lower end of joint 7's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="pose_lower[8]" valueReference="187" causality="parameter" variability="fixed" description="Lower end of joint 8's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="-90.0"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="pose_upper[1]" valueReference="190" causality="parameter" variability="fixed" description="Upper end of joint 1's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="pose_upper[2]" valueReference="191" causality="parameter" variability="fixed" description="Upper end of joint 2's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="85.0"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="pose_upper[3]" valueReference="192" causality="parameter" variability="fixed" description="Upper end of joint 3's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="pose_upper[4]" valueReference="193" causality="parameter" variability="fixed" description="Upper end of joint 4's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="pose_upper[5]" valueReference="194" causality="parameter" variability="fixed" description="Upper end of joint 5's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="pose_upper[6]" valueReference="195" causality="parameter" variability="fixed" description="Upper end of joint 6's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="pose_upper[7]" valueReference="196" causality="parameter" variability="fixed" description="Upper end of joint 7's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="pose_upper[8]" valueReference="197" causality="parameter" variability="fixed" description="Upper end of joint 8's admissible angle range (deg, the D-H joint angle as pose gives it, relative to the previous section): the working pose must lie within pose_lower and pose_upper, else the FMU refuses it by name (default: the paper's boom in working use, the slew within a half turn each way)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="beta" valueReference="50" causality="parameter" variability="fixed" description="Newmark beta (1/4: average acceleration, unconditionally stable)">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="gamma" valueReference="51" causality="parameter" variability="fixed" description="Newmark gamma (1/2: second order, no numerical damping)">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="h_internal" valueReference="52" causality="parameter" variability="fixed" description="Largest internal integration step; each communication step is split into equal sub-steps no longer than this">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="corr_time" valueReference="53" causality="parameter" variability="fixed" description="Correlation time l of the force interval process, rho(t) = exp(-|t|/l)">
      <Real unit="s" start="2.0"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="corr_cross" valueReference="54" causality="parameter" variability="fixed" description="Uniform correlation coefficient between the seven force channels (joint coupling only), in [-0.16666666666666666, 1]">
      <Real unit="1" min="-0.16666666666666666" max="1" start="0.0"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="mass_model" valueReference="60" causality="parameter" variability="fixed" description="1 (default): consistent mass matrix of the planar chain about the pose, distal sections included; 0: the paper's diagonal inertia (I1 = 1/2 m d^2, Ij = 1/3 m l^2), which leaves out the distal sections' mass">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="coupling" valueReference="61" causality="parameter" variability="fixed" description="0: one joint ellipsoid over all seven channels (the paper); 1: an independent ellipsoid per channel (half-widths add)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="bounds_enabled" valueReference="62" causality="parameter" variability="fixed" description="Compute the exact interval bounds (off for sample-only Monte Carlo instances)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="allow_conditional_stability" valueReference="63" causality="parameter" variability="fixed" description="Accept Newmark parameters outside unconditional stability (gamma &lt; 1/2 or beta &lt; gamma/2)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="line_mass" valueReference="64" causality="parameter" variability="fixed" description="Mass of the concrete in the delivery line per metre of every section 2..8, added along each section (default: full DN125 line at 2400 kg/m3, rho pi d^2/4; 0 = empty line)">
      <Real unit="kg/m" min="0" start="29.45243112740431"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="gravity_stiffness" valueReference="65" causality="parameter" variability="fixed" description="Include the geometric stiffness of gravity about the pose, K_g = diag(-g sin(phi_k) l_k (m_k/2 + sum of distal masses)); the pose is the loaded equilibrium (the cylinders hold the static load)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="validity_limit" valueReference="66" causality="parameter" variability="fixed" description="Largest rotation (absolute value of any rotation bound of rods 2..8) for which the linear model is taken as valid; beyond it the FMU warns once and the output valid becomes false">
      <Real unit="deg" start="5.0"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="damping_model" valueReference="67" causality="parameter" variability="fixed" description="0 (default): joint dampers c[2..8], the chain of Table 3 read with the text (first mode 0.37 %); 1: mass-proportional damping C = alpha M (paper section 2, alpha typically 0.01 to 10 1/s), alpha from damping_alpha or from damping_ratio_target">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="damping_alpha" valueReference="68" causality="parameter" variability="fixed" description="alpha of C = alpha M (damping_model = 1), used when damping_ratio_target is 0; every mode n then has the damping ratio alpha / (2 omega_n)">
      <Real unit="1/s" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="damping_ratio_target" valueReference="69" causality="parameter" variability="fixed" description="The first mode's damping ratio that sets alpha of C = alpha M (damping_model = 1): alpha = 2 zeta omega_1 with omega_1 the first undamped natural frequency at the pose (rad/s); 0: use damping_alpha. Must be below 1">
      <Real unit="1" min="0" max="1" start="0.0"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="stiffness_scale_lower" valueReference="150" causality="parameter" variability="fixed" description="Common scale of the joint stiffnesses k[2..8], lower end of its range (the structure box, typical not measured: +-10 %; equal ends: known). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="0.9"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="stiffness_scale_upper" valueReference="151" causality="parameter" variability="fixed" description="Common scale of the joint stiffnesses k[2..8], upper end of its range (the structure box, typical not measured: +-10 %; equal ends: known). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.1"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="k_scale_lower[1]" valueReference="152" causality="parameter" variability="fixed" description="Scale of joint 1's stiffness k[1] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="k_scale_lower[2]" valueReference="153" causality="parameter" variability="fixed" description="Scale of joint 2's stiffness k[2] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="k_scale_lower[3]" valueReference="154" causality="parameter" variability="fixed" description="Scale of joint 3's stiffness k[3] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="k_scale_lower[4]" valueReference="155" causality="parameter" variability="fixed" description="Scale of joint 4's stiffness k[4] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="k_scale_lower[5]" valueReference="156" causality="parameter" variability="fixed" description="Scale of joint 5's stiffness k[5] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="k_scale_lower[6]" valueReference="157" causality="parameter" variability="fixed" description="Scale of joint 6's stiffness k[6] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="k_scale_lower[7]" valueReference="158" causality="parameter" variability="fixed" description="Scale of joint 7's stiffness k[7] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="k_scale_lower[8]" valueReference="159" causality="parameter" variability="fixed" description="Scale of joint 8's stiffness k[8] on top of the common scale, lower end of its range (1: known; k_scale_lower[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="k_scale_upper[1]" valueReference="162" causality="parameter" variability="fixed" description="Scale of joint 1's stiffness k[1] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="k_scale_upper[2]" valueReference="163" causality="parameter" variability="fixed" description="Scale of joint 2's stiffness k[2] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="k_scale_upper[3]" valueReference="164" causality="parameter" variability="fixed" description="Scale of joint 3's stiffness k[3] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="k_scale_upper[4]" valueReference="165" causality="parameter" variability="fixed" description="Scale of joint 4's stiffness k[4] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="k_scale_upper[5]" valueReference="166" causality="parameter" variability="fixed" description="Scale of joint 5's stiffness k[5] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="k_scale_upper[6]" valueReference="167" causality="parameter" variability="fixed" description="Scale of joint 6's stiffness k[6] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="k_scale_upper[7]" valueReference="168" causality="parameter" variability="fixed" description="Scale of joint 7's stiffness k[7] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="k_scale_upper[8]" valueReference="169" causality="parameter" variability="fixed" description="Scale of joint 8's stiffness k[8] on top of the common scale, upper end of its range (1: known; k_scale_upper[1] is unused: the slewing joint is disregarded). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="damping_scale_lower" valueReference="170" causality="parameter" variability="fixed" description="Scale of the damping (the joint dampers c[2..8], or alpha of C = alpha M), lower end of its range (typical, not measured: 0.5 to 2; its lower end must leave every mode damped). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="0.5"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="damping_scale_upper" valueReference="171" causality="parameter" variability="fixed" description="Scale of the damping (the joint dampers c[2..8], or alpha of C = alpha M), upper end of its range (typical, not measured: 0.5 to 2; its lower end must leave every mode damped). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="1" min="0" start="2.0"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="line_density_lower" valueReference="172" causality="parameter" variability="fixed" description="Density of the concrete in the filled line, lower end of its range; line_mass is taken at the range's midpoint and scales with the density (in boomsim study: the PipelineForce's density range, which it must equal). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="kg/m3" min="0" start="2350.0"/>
    </ScalarVariable>
    <!-- 94 --><ScalarVariable name="line_density_upper" valueReference="173" causality="parameter" variability="fixed" description="Density of the concrete in the filled line, upper end of its range; line_mass is taken at the range's midpoint and scales with the density (in boomsim study: the PipelineForce's density range, which it must equal). The Boom FMU computes its bounds for the nominal structure (scale 1) and only checks the structure ranges; boomsim study bounds over them.">
      <Real unit="kg/m3" min="0" start="2450.0"/>
    </ScalarVariable>
    <!-- 95 --><ScalarVariable name="mode_frequency[1]" valueReference="71" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 1 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 96 --><ScalarVariable name="mode_frequency[2]" valueReference="72" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 2 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 97 --><ScalarVariable name="mode_frequency[3]" valueReference="73" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 3 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 98 --><ScalarVariable name="mode_frequency[4]" valueReference="74" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 4 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 99 --><ScalarVariable name="mode_frequency[5]" valueReference="75" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 5 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 100 --><ScalarVariable name="mode_frequency[6]" valueReference="76" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 6 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 101 --><ScalarVariable name="mode_frequency[7]" valueReference="77" causality="calculatedParameter" variability="fixed" initial="calculated" description="Natural frequency of mode 7 at the pose (Hz): |lambda|/(2 pi) of the damped eigenvalue lambda, modes in ascending order">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 102 --><ScalarVariable name="mode_damping[1]" valueReference="81" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 1 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 103 --><ScalarVariable name="mode_damping[2]" valueReference="82" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 2 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 104 --><ScalarVariable name="mode_damping[3]" valueReference="83" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 3 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 105 --><ScalarVariable name="mode_damping[4]" valueReference="84" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 4 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 106 --><ScalarVariable name="mode_damping[5]" valueReference="85" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 5 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 107 --><ScalarVariable name="mode_damping[6]" valueReference="86" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 6 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 108 --><ScalarVariable name="mode_damping[7]" valueReference="87" causality="calculatedParameter" variability="fixed" initial="calculated" description="Damping ratio of mode 7 at the pose: -Re(lambda)/|lambda|">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 109 --><ScalarVariable name="stiffness_min_eigenvalue" valueReference="90" causality="calculatedParameter" variability="fixed" initial="calculated" description="Smallest eigenvalue of the stiffness matrix K + K_g about the pose (must be positive: the boom holds the pose)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 110 --><ScalarVariable name="damping_alpha_used" valueReference="91" causality="calculatedParameter" variability="fixed" initial="calculated" description="alpha of C = alpha M in use (1/s): damping_alpha, or the value damping_ratio_target gives; 0 with joint dampers (damping_model = 0)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 111 --><ScalarVariable name="F_mid[2]" valueReference="102" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 2">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 112 --><ScalarVariable name="F_mid[3]" valueReference="103" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 3">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 113 --><ScalarVariable name="F_mid[4]" valueReference="104" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 4">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 114 --><ScalarVariable name="F_mid[5]" valueReference="105" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 5">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 115 --><ScalarVariable name="F_mid[6]" valueReference="106" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 6">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 116 --><ScalarVariable name="F_mid[7]" valueReference="107" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 7">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 117 --><ScalarVariable name="F_mid[8]" valueReference="108" causality="input" variability="continuous" description="Midpoint of the force magnitude at the pipe bend of joint 8">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 118 --><ScalarVariable name="F_rad[2]" valueReference="112" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 2">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 119 --><ScalarVariable name="F_rad[3]" valueReference="113" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 3">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 120 --><ScalarVariable name="F_rad[4]" valueReference="114" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 4">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 121 --><ScalarVariable name="F_rad[5]" valueReference="115" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 5">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 122 --><ScalarVariable name="F_rad[6]" valueReference="116" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 6">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 123 --><ScalarVariable name="F_rad[7]" valueReference="117" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 7">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 124 --><ScalarVariable name="F_rad[8]" valueReference="118" causality="input" variability="continuous" description="Radius (&gt;= 0) of the force magnitude interval at the pipe bend of joint 8">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 125 --><ScalarVariable name="dir_x[2]" valueReference="122" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 2">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 126 --><ScalarVariable name="dir_x[3]" valueReference="123" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 3">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 127 --><ScalarVariable name="dir_x[4]" valueReference="124" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 4">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 128 --><ScalarVariable name="dir_x[5]" valueReference="125" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 5">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 129 --><ScalarVariable name="dir_x[6]" valueReference="126" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 6">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 130 --><ScalarVariable name="dir_x[7]" valueReference="127" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 7">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 131 --><ScalarVariable name="dir_x[8]" valueReference="128" causality="input" variability="continuous" description="Horizontal component of the unit force direction at the bend of joint 8">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 132 --><ScalarVariable name="dir_z[2]" valueReference="132" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 2">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 133 --><ScalarVariable name="dir_z[3]" valueReference="133" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 3">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 134 --><ScalarVariable name="dir_z[4]" valueReference="134" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 4">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 135 --><ScalarVariable name="dir_z[5]" valueReference="135" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 5">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 136 --><ScalarVariable name="dir_z[6]" valueReference="136" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 6">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 137 --><ScalarVariable name="dir_z[7]" valueReference="137" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 7">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 138 --><ScalarVariable name="dir_z[8]" valueReference="138" causality="input" variability="continuous" description="Vertical (up) component of the unit force direction at the bend of joint 8">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 139 --><ScalarVariable name="F_sample[2]" valueReference="142" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 2 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 140 --><ScalarVariable name="F_sample[3]" valueReference="143" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 3 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 141 --><ScalarVariable name="F_sample[4]" valueReference="144" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 4 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 142 --><ScalarVariable name="F_sample[5]" valueReference="145" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 5 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 143 --><ScalarVariable name="F_sample[6]" valueReference="146" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 6 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 144 --><ScalarVariable name="F_sample[7]" valueReference="147" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 7 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 145 --><ScalarVariable name="F_sample[8]" valueReference="148" causality="input" variability="continuous" description="One admissible realisation of the force magnitude at the bend of joint 8 (Monte Carlo)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 146 --><ScalarVariable name="theta_mid[1]" valueReference="201" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 1 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 147 --><ScalarVariable name="theta_mid[2]" valueReference="202" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 2 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 148 --><ScalarVariable name="theta_mid[3]" valueReference="203" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 3 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 149 --><ScalarVariable name="theta_mid[4]" valueReference="204" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 4 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 150 --><ScalarVariable name="theta_mid[5]" valueReference="205" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 5 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 151 --><ScalarVariable name="theta_mid[6]" valueReference="206" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 6 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 152 --><ScalarVariable name="theta_mid[7]" valueReference="207" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 7 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 153 --><ScalarVariable name="theta_mid[8]" valueReference="208" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 8 (absolute rotation about the pose) under the midpoint force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 154 --><ScalarVariable name="theta_lower[1]" valueReference="211" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 1">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 155 --><ScalarVariable name="theta_lower[2]" valueReference="212" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 2">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 156 --><ScalarVariable name="theta_lower[3]" valueReference="213" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 3">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 157 --><ScalarVariable name="theta_lower[4]" valueReference="214" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 4">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 158 --><ScalarVariable name="theta_lower[5]" valueReference="215" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 5">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 159 --><ScalarVariable name="theta_lower[6]" valueReference="216" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 6">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 160 --><ScalarVariable name="theta_lower[7]" valueReference="217" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 7">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 161 --><ScalarVariable name="theta_lower[8]" valueReference="218" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the angular offset of rod 8">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 162 --><ScalarVariable name="theta_upper[1]" valueReference="221" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 1">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 163 --><ScalarVariable name="theta_upper[2]" valueReference="222" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 2">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 164 --><ScalarVariable name="theta_upper[3]" valueReference="223" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 3">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 165 --><ScalarVariable name="theta_upper[4]" valueReference="224" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 4">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 166 --><ScalarVariable name="theta_upper[5]" valueReference="225" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 5">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 167 --><ScalarVariable name="theta_upper[6]" valueReference="226" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 6">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 168 --><ScalarVariable name="theta_upper[7]" valueReference="227" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 7">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 169 --><ScalarVariable name="theta_upper[8]" valueReference="228" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the angular offset of rod 8">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 170 --><ScalarVariable name="theta_sample[1]" valueReference="231" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 1 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 171 --><ScalarVariable name="theta_sample[2]" valueReference="232" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 2 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 172 --><ScalarVariable name="theta_sample[3]" valueReference="233" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 3 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 173 --><ScalarVariable name="theta_sample[4]" valueReference="234" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 4 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 174 --><ScalarVariable name="theta_sample[5]" valueReference="235" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 5 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 175 --><ScalarVariable name="theta_sample[6]" valueReference="236" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 6 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 176 --><ScalarVariable name="theta_sample[7]" valueReference="237" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 7 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 177 --><ScalarVariable name="theta_sample[8]" valueReference="238" causality="output" variability="continuous" initial="calculated" description="Angular offset of rod 8 under the sample force">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 178 --><ScalarVariable name="offset_mid[1]" valueReference="241" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 1, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 179 --><ScalarVariable name="offset_mid[2]" valueReference="242" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 2, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 180 --><ScalarVariable name="offset_mid[3]" valueReference="243" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 3, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 181 --><ScalarVariable name="offset_mid[4]" valueReference="244" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 4, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 182 --><ScalarVariable name="offset_mid[5]" valueReference="245" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 5, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 183 --><ScalarVariable name="offset_mid[6]" valueReference="246" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 6, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 184 --><ScalarVariable name="offset_mid[7]" valueReference="247" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 7, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 185 --><ScalarVariable name="offset_mid[8]" valueReference="248" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 8, l_i sin(theta_mid_i) (paper eq. 28)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 186 --><ScalarVariable name="offset_lower[1]" valueReference="251" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 1, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 187 --><ScalarVariable name="offset_lower[2]" valueReference="252" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 2, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 188 --><ScalarVariable name="offset_lower[3]" valueReference="253" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 3, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 189 --><ScalarVariable name="offset_lower[4]" valueReference="254" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 4, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 190 --><ScalarVariable name="offset_lower[5]" valueReference="255" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 5, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 191 --><ScalarVariable name="offset_lower[6]" valueReference="256" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 6, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 192 --><ScalarVariable name="offset_lower[7]" valueReference="257" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 7, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 193 --><ScalarVariable name="offset_lower[8]" valueReference="258" causality="output" variability="continuous" initial="calculated" description="Lower bound of the boom end offset of rod 8, l_i sin(theta_lower_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 194 --><ScalarVariable name="offset_upper[1]" valueReference="261" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 1, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 195 --><ScalarVariable name="offset_upper[2]" valueReference="262" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 2, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 196 --><ScalarVariable name="offset_upper[3]" valueReference="263" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 3, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 197 --><ScalarVariable name="offset_upper[4]" valueReference="264" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 4, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 198 --><ScalarVariable name="offset_upper[5]" valueReference="265" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 5, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 199 --><ScalarVariable name="offset_upper[6]" valueReference="266" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 6, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 200 --><ScalarVariable name="offset_upper[7]" valueReference="267" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 7, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 201 --><ScalarVariable name="offset_upper[8]" valueReference="268" causality="output" variability="continuous" initial="calculated" description="Upper bound of the boom end offset of rod 8, l_i sin(theta_upper_i)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 202 --><ScalarVariable name="offset_sample[1]" valueReference="271" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 1 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 203 --><ScalarVariable name="offset_sample[2]" valueReference="272" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 2 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 204 --><ScalarVariable name="offset_sample[3]" valueReference="273" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 3 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 205 --><ScalarVariable name="offset_sample[4]" valueReference="274" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 4 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 206 --><ScalarVariable name="offset_sample[5]" valueReference="275" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 5 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 207 --><ScalarVariable name="offset_sample[6]" valueReference="276" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 6 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 208 --><ScalarVariable name="offset_sample[7]" valueReference="277" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 7 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 209 --><ScalarVariable name="offset_sample[8]" valueReference="278" causality="output" variability="continuous" initial="calculated" description="Boom end offset of rod 8 under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 210 --><ScalarVariable name="tip_mid" valueReference="280" causality="output" variability="continuous" initial="calculated" description="Vertical displacement of the boom tip (linearised kinematics) under the midpoint force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 211 --><ScalarVariable name="tip_lower" valueReference="281" causality="output" variability="continuous" initial="calculated" description="Exact lower bound of the vertical tip displacement">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 212 --><ScalarVariable name="tip_upper" valueReference="282" causality="output" variability="continuous" initial="calculated" description="Exact upper bound of the vertical tip displacement">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 213 --><ScalarVariable name="tip_sample" valueReference="283" causality="output" variability="continuous" initial="calculated" description="Vertical tip displacement under the sample force">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 214 --><ScalarVariable name="section_angle[1]" valueReference="291" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 1 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 215 --><ScalarVariable name="section_angle[2]" valueReference="292" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 2 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 216 --><ScalarVariable name="section_angle[3]" valueReference="293" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 3 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 217 --><ScalarVariable name="section_angle[4]" valueReference="294" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 4 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 218 --><ScalarVariable name="section_angle[5]" valueReference="295" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 5 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 219 --><ScalarVariable name="section_angle[6]" valueReference="296" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 6 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 220 --><ScalarVariable name="section_angle[7]" valueReference="297" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 7 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 221 --><ScalarVariable name="section_angle[8]" valueReference="298" causality="output" variability="continuous" initial="calculated" description="Absolute elevation of section 8 (pose plus theta_mid; the turret, index 1, is vertical: 90 deg)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 222 --><ScalarVariable name="valid" valueReference="300" causality="output" variability="discrete" initial="calculated" description="True while every rotation bound of rods 2..8 has stayed within +-validity_limit since the start (the linear model is in its range); false from the first step that left it">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
