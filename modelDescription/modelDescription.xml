<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tether" guid="{c317eedd-3812-3ce3-056d-9cf6c77a7440}" description="Extensible, massive space tether between two end bodies in orbit: lumped-mass cable, central/J2/uniform gravity, reel deployment and retrieval, implicit SDIRK4 or explicit Dormand-Prince integration" author="tether-fmu developers" version="0.1.0" generationTool="tether-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Tether" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m3/s2">
      <BaseUnit m="3" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="T">
      <BaseUnit kg="1" s="-2" A="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="GravityModel">
      <Enumeration>
        <Item name="central" value="1" description="Point-mass planet with optional J2"/>
        <Item name="uniform" value="2" description="Constant g along -z of a ground frame"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SolverMethod">
      <Enumeration>
        <Item name="implicit" value="1" description="SDIRK4, L-stable, block-tridiagonal Newton"/>
        <Item name="explicit" value="2" description="Dormand-Prince 5(4)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Error and fatal status messages (always on)"/>
    <Category name="logStatusWarning" description="Warning and discard status messages (always on)"/>
    <Category name="logEvents" description="FMI calls, state changes and events"/>
    <Category name="logSolver" description="Integrator and solver diagnostics"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="5431.2" stepSize="10.0"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="planet.mu" valueReference="1" description="Gravitational parameter" causality="parameter" variability="fixed">
      <Real unit="m3/s2" start="398600441800000.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="planet.radius" valueReference="2" description="Equatorial radius" causality="parameter" variability="fixed">
      <Real unit="m" start="6378137.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="planet.J2" valueReference="3" description="Oblateness coefficient J2; 0 switches it off" causality="parameter" variability="fixed">
      <Real unit="1" start="0.00108262668"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="planet.rotationRate" valueReference="4" description="Planet rotation rate, for the co-rotating atmosphere and magnetic field" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="7.2921159e-5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gravity.model" valueReference="5" description="Gravity field: central (1) or uniform (2)" causality="parameter" variability="fixed">
      <Enumeration declaredType="GravityModel" start="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gravity.g" valueReference="6" description="Uniform gravity (uniform model only)" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.80665"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="orbit.altitude" valueReference="7" description="Perigee altitude above a sphere of planet.radius of the CM&apos;s orbit (A&apos;s orbit when endA.fixed)" causality="parameter" variability="fixed">
      <Real unit="m" start="300000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="orbit.eccentricity" valueReference="8" description="Orbit eccentricity" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="orbit.inclination" valueReference="9" description="Orbit inclination" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.497419"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="orbit.raan" valueReference="10" description="Right ascension of the ascending node" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="orbit.argPerigee" valueReference="11" description="Argument of perigee" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="orbit.trueAnomaly" valueReference="12" description="True anomaly of the CM (of A when fixed) at t = 0" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="endA.mass" valueReference="13" description="Mass of A at t = 0, including tether still on its reel" causality="parameter" variability="fixed">
      <Real unit="kg" start="100000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="endB.mass" valueReference="14" description="Mass of B" causality="parameter" variability="fixed">
      <Real unit="kg" start="500.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="endA.fixed" valueReference="15" description="A follows its unperturbed path: its Kepler orbit (central) or the origin (uniform)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="tether.length" valueReference="16" description="Initial unstretched deployed length" causality="parameter" variability="fixed">
      <Real unit="m" start="20000.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="tether.EA" valueReference="17" description="Axial stiffness" causality="parameter" variability="fixed">
      <Real unit="N" start="100000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="tether.linearDensity" valueReference="18" description="Mass per unstretched length" causality="parameter" variability="fixed">
      <Real unit="kg/m" start="0.005"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="tether.damping" valueReference="19" description="Kelvin-Voigt coefficient: damping tension = damping * d(strain)/dt. Default: damping/EA = 2e-3 s, the material time constant of seed 002&apos;s Kevlar (Ka l / (Ke l)), a loss factor of about 0.013 at 1 Hz as measured for aramid fibre" causality="parameter" variability="fixed">
      <Real unit="N.s" start="200.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="tether.segments" valueReference="20" description="Number of segments at t = 0; deployment may insert or remove segments (output segments)" causality="parameter" variability="fixed">
      <Integer min="1" max="100000" start="20"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="init.pitch" valueReference="21" description="Initial in-plane libration angle of the straight tether" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="init.roll" valueReference="22" description="Initial out-of-plane libration angle of the straight tether" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="init.pitchRate" valueReference="23" description="Initial pitch rate relative to the orbital frame" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="init.rollRate" valueReference="24" description="Initial roll rate relative to the orbital frame" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="init.deployUp" valueReference="25" description="B starts above A (true) or below" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="init.equilibriumStretch" valueReference="26" description="Segments start at the stretch of the relative equilibrium on the local vertical; false: unstretched" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="solver.method" valueReference="27" description="Integrator: implicit (1, SDIRK4) or explicit (2, Dormand-Prince 5(4))" causality="parameter" variability="fixed">
      <Enumeration declaredType="SolverMethod" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="solver.relTol" valueReference="28" description="Relative tolerance of the integrator; a tolerance given by the importer when it sets up the experiment takes precedence" causality="parameter" variability="tunable">
      <Real unit="1" start="1e-6"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="reel.minLength" valueReference="29" description="Retrieval stops at this deployed length (a warning is logged once)" causality="parameter" variability="fixed">
      <Real unit="m" start="10.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="reel.segmentLength" valueReference="30" description="Unstretched length of segments inserted or removed at the reel; 0: (deployed length) / tether.segments" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="tether.kappa" valueReference="31" description="Low-tension coefficient of seed 001 eq. 1, strain = -(kappa/T)^2 + T/EA (wrinkles straightening at small tension); 0: bilinear law" causality="parameter" variability="fixed">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="atmosphere.model" valueReference="32" description="Atmosphere for aerodynamic drag: none (1) or exponential (2, Vallado table 8-4 after CIRA-72, co-rotating). An Integer rather than an FMI Enumeration so that every importer can set it (OSP libcosim ignores Enumeration variables)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="tether.dragCoefficient" valueReference="33" description="Drag coefficient of the tether, on the velocity component normal to it (free-molecular cylinder: 2.2)" causality="parameter" variability="fixed">
      <Real unit="1" start="2.2"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="tether.diameter" valueReference="34" description="Tether diameter for drag (TSS-1: 2.5 mm)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="endA.dragCoefficient" valueReference="35" description="Drag coefficient of A" causality="parameter" variability="fixed">
      <Real unit="1" start="2.2"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="endA.dragArea" valueReference="36" description="Drag reference area of A; 0: no drag on A" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="endB.dragCoefficient" valueReference="37" description="Drag coefficient of B" causality="parameter" variability="fixed">
      <Real unit="1" start="2.2"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="endB.dragArea" valueReference="38" description="Drag reference area of B; 0: no drag on B" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="magnetic.B0" valueReference="39" description="Dipole field strength at the magnetic equator on the planet&apos;s surface" causality="parameter" variability="fixed">
      <Real unit="T" start="3.12e-5"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="magnetic.tilt" valueReference="40" description="Dipole tilt from the spin axis" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="magnetic.tiltLongitude" valueReference="41" description="Inertial longitude of the dipole&apos;s northern end at t = 0; it turns with the planet" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="tether.breakingTension" valueReference="42" description="Tension at which a segment severs (as TSS-1R&apos;s did); 0: unbreakable. Both pieces fly on with their bodies" causality="parameter" variability="fixed">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="reel.mode" valueReference="43" description="Reel drive: rate (1, the payout follows reel.rate) or tension (2, reel.tensionCommand brakes the payout, whose speed is a state; the initial speed is reel.rate&apos;s value at initialization). An Integer rather than an FMI Enumeration so that every importer can set it (OSP libcosim ignores Enumeration variables)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="reel.inertia" valueReference="44" description="Equivalent inertia of the reel referred to the tether exit, I_reel / r_reel^2 (tension mode): inertia * d(reel.speed)/dt = tension.A - reel.tensionCommand" causality="parameter" variability="fixed">
      <Real unit="kg" start="10.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="endA.rigid" valueReference="45" description="endA is a rigid body with attitude (inertia, tether attachment offset, gravity-gradient torque, torque inputs) instead of a point mass" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="endA.inertia.xx" valueReference="46" description="Moment of inertia of endA about its centre of mass, body axis x (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="endA.inertia.yy" valueReference="47" description="Moment of inertia of endA about its centre of mass, body axis y (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="endA.inertia.zz" valueReference="48" description="Moment of inertia of endA about its centre of mass, body axis z (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="endA.inertia.xy" valueReference="49" description="Product of inertia of endA: the (x, y) entry of its inertia tensor (-sum m x y)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="endA.inertia.xz" valueReference="50" description="Product of inertia of endA: the (x, z) entry of its inertia tensor (-sum m x z)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="endA.inertia.yz" valueReference="51" description="Product of inertia of endA: the (y, z) entry of its inertia tensor (-sum m y z)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="endA.attachment.x" valueReference="52" description="Tether attachment point of endA from its centre of mass, body axis x (seed 001 Table 1: 10 m for the orbiter)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="endA.attachment.y" valueReference="53" description="Tether attachment point of endA from its centre of mass, body axis y (seed 001 Table 1: 10 m for the orbiter)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="endA.attachment.z" valueReference="54" description="Tether attachment point of endA from its centre of mass, body axis z (seed 001 Table 1: 10 m for the orbiter)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="endA.initialRate.x" valueReference="55" description="Initial angular rate of endA relative to the orbital frame, body axis x; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="endA.initialRate.y" valueReference="56" description="Initial angular rate of endA relative to the orbital frame, body axis y; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="endA.initialRate.z" valueReference="57" description="Initial angular rate of endA relative to the orbital frame, body axis z; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="endB.rigid" valueReference="58" description="endB is a rigid body with attitude (inertia, tether attachment offset, gravity-gradient torque, torque inputs) instead of a point mass" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="endB.inertia.xx" valueReference="59" description="Moment of inertia of endB about its centre of mass, body axis x (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="125.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="endB.inertia.yy" valueReference="60" description="Moment of inertia of endB about its centre of mass, body axis y (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="125.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="endB.inertia.zz" valueReference="61" description="Moment of inertia of endB about its centre of mass, body axis z (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="125.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="endB.inertia.xy" valueReference="62" description="Product of inertia of endB: the (x, y) entry of its inertia tensor (-sum m x y)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="endB.inertia.xz" valueReference="63" description="Product of inertia of endB: the (x, z) entry of its inertia tensor (-sum m x z)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="endB.inertia.yz" valueReference="64" description="Product of inertia of endB: the (y, z) entry of its inertia tensor (-sum m y z)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="endB.attachment.x" valueReference="65" description="Tether attachment point of endB from its centre of mass, body axis x (seed 001 Table 1: 0.75 m for the subsatellite)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="endB.attachment.y" valueReference="66" description="Tether attachment point of endB from its centre of mass, body axis y (seed 001 Table 1: 0.75 m for the subsatellite)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="endB.attachment.z" valueReference="67" description="Tether attachment point of endB from its centre of mass, body axis z (seed 001 Table 1: 0.75 m for the subsatellite)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="endB.initialRate.x" valueReference="68" description="Initial angular rate of endB relative to the orbital frame, body axis x; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="endB.initialRate.y" valueReference="69" description="Initial angular rate of endB relative to the orbital frame, body axis y; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="endB.initialRate.z" valueReference="70" description="Initial angular rate of endB relative to the orbital frame, body axis z; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="solver.maxSteps" valueReference="71" description="Internal step attempts (accepted or rejected) allowed in one communication step before it gives up with a discard status; 0: automatic, 2e6 / (number of nodes) but at least 500 (90 909 for 20 segments), which bounds a hopeless step to seconds of CPU at any mesh size" causality="parameter" variability="tunable">
      <Integer min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="analysis.modes" valueReference="72" description="Linear analysis at initialization (and every analysis.interval): the modes of the simulated equations linearised about the current state in the CM orbital frame, outputs modes.*; off by default (it costs about 3.5 ms at 20 segments, 70 ms at 1000)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="analysis.interval" valueReference="73" description="Simulated time between linear analyses after initialization, at the first communication point at or after each interval (the modes then follow a deployment); 0: at initialization only" causality="parameter" variability="tunable">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="analysis.exportFile" valueReference="74" description="MAT-file (MATLAB Level 5: MATLAB load, scipy.io.loadmat) to write the linear model to at analysis.exportTime: A, B, C, D, the names and units of states, inputs and outputs, the operating point and the eigenvalues (docs/linear-analysis.md); empty: none. A path that cannot be written fails the call with an error status" causality="parameter" variability="tunable">
      <String start=""/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="analysis.exportTime" valueReference="75" description="When the linear model is written to analysis.exportFile: at the first communication point at or after this time, or at initialization when it is not after the start time" causality="parameter" variability="tunable">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="init.trim" valueReference="76" description="Start at the relative equilibrium under the initial inputs, found by a Newton solve of the model&apos;s own equations in the CM orbital frame: the shape curved by the electrodynamic force of tether.current or by drag, the rigid bodies&apos; attitudes, a tension-mode reel&apos;s length at which the tether pulls reel.tensionCommand. If it does not converge (or reel.rate pays out), a warning and the start of init.equilibriumStretch" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="reel.maxSpeed" valueReference="79" description="Largest payout or retrieval speed of the tension-mode reel: its drive holds reel.speed within +-maxSpeed whatever the tether does (a cut or slack tether is reeled in at this speed at most). Rate mode follows reel.rate as commanded" causality="parameter" variability="fixed">
      <Real unit="m/s" start="25.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="reel.maxAcceleration" valueReference="80" description="Largest payout acceleration of the tension-mode reel, either way: d(reel.speed)/dt = (tension.A - reel.tensionCommand) / reel.inertia, limited to +-maxAcceleration" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="5.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="reel.rate" valueReference="100" description="Rate of change of the unstretched deployed length at A; positive pays out" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="endA.thrust.radial" valueReference="101" description="External force on A, radial component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="endA.thrust.alongTrack" valueReference="102" description="External force on A, along-track component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="endA.thrust.normal" valueReference="103" description="External force on A, orbit-normal component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="endB.thrust.radial" valueReference="104" description="External force on B, radial component in the CM&apos;s orbital frame" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="endB.thrust.alongTrack" valueReference="105" description="External force on B, along-track component in the CM&apos;s orbital frame" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="endB.thrust.normal" valueReference="106" description="External force on B, orbit-normal component in the CM&apos;s orbital frame" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="tether.current" valueReference="107" description="Current in the tether, positive from A towards B; force I dl x B per segment in the dipole field" causality="input" variability="continuous">
      <Real unit="A" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="reel.tensionCommand" valueReference="108" description="Braking tension of the reel in tension mode (reel.mode = tension), &gt;= 0: the payout accelerates while tension.A exceeds it and slows (or reels in) while it is larger" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="endA.torque.x" valueReference="109" description="Torque on rigid A about its centre of mass, body axis x (ignored unless endA.rigid)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="endA.torque.y" valueReference="110" description="Torque on rigid A about its centre of mass, body axis y (ignored unless endA.rigid)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="endA.torque.z" valueReference="111" description="Torque on rigid A about its centre of mass, body axis z (ignored unless endA.rigid)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="endB.torque.x" valueReference="112" description="Torque on rigid B about its centre of mass, body axis x (ignored unless endB.rigid)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="endB.torque.y" valueReference="113" description="Torque on rigid B about its centre of mass, body axis y (ignored unless endB.rigid)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="endB.torque.z" valueReference="114" description="Torque on rigid B about its centre of mass, body axis z (ignored unless endB.rigid)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="tension.A" valueReference="200" description="Tension in the segment at A&apos;s attachment, damping included" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="tension.B" valueReference="201" description="Tension in the segment at B&apos;s attachment, damping included" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="tension.max" valueReference="202" description="Largest segment tension" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="tension.profile[1]" valueReference="203" description="Tension at 0% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="tension.profile[2]" valueReference="204" description="Tension at 10% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="tension.profile[3]" valueReference="205" description="Tension at 20% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="tension.profile[4]" valueReference="206" description="Tension at 30% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="tension.profile[5]" valueReference="207" description="Tension at 40% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="tension.profile[6]" valueReference="208" description="Tension at 50% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="tension.profile[7]" valueReference="209" description="Tension at 60% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="tension.profile[8]" valueReference="210" description="Tension at 70% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="tension.profile[9]" valueReference="211" description="Tension at 80% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="tension.profile[10]" valueReference="212" description="Tension at 90% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="tension.profile[11]" valueReference="213" description="Tension at 100% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="elongation" valueReference="214" description="length.stretched - length.unstretched" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="strain.max" valueReference="215" description="Largest segment strain" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="length.unstretched" valueReference="216" description="Deployed unstretched length" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="length.stretched" valueReference="217" description="Sum of segment lengths (arc length of the polyline)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="distance" valueReference="218" description="Straight-line distance between the attachment points" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="libration.pitch" valueReference="219" description="In-plane libration: atan2(u.t, u.r) of the upward tether line in the CM orbital frame" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="libration.roll" valueReference="220" description="Out-of-plane libration: asin(u.h)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="cm.altitude" valueReference="221" description="Altitude of the system centre of mass (above planet.radius; z under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="energy.total" valueReference="222" description="Kinetic + gravitational + elastic energy of bodies and deployed tether" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="mass.total" valueReference="223" description="End bodies (including tether on the reel) + deployed tether" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="segments" valueReference="224" description="Current number of segments" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="slack" valueReference="225" description="Some segment carries zero tension" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="endA.position.x" valueReference="226" description="Position of endA, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="endA.position.y" valueReference="227" description="Position of endA, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="endA.position.z" valueReference="228" description="Position of endA, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="endA.velocity.x" valueReference="229" description="Velocity of endA, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="endA.velocity.y" valueReference="230" description="Velocity of endA, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="endA.velocity.z" valueReference="231" description="Velocity of endA, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="endB.position.x" valueReference="232" description="Position of endB, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="endB.position.y" valueReference="233" description="Position of endB, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="endB.position.z" valueReference="234" description="Position of endB, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="endB.velocity.x" valueReference="235" description="Velocity of endB, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="endB.velocity.y" valueReference="236" description="Velocity of endB, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="endB.velocity.z" valueReference="237" description="Velocity of endB, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="relative.radial" valueReference="238" description="B relative to A in the system CM&apos;s orbital frame: radial" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="relative.alongTrack" valueReference="239" description="B relative to A in the system CM&apos;s orbital frame: alongTrack" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="relative.normal" valueReference="240" description="B relative to A in the system CM&apos;s orbital frame: normal" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="drag.tether" valueReference="241" description="Magnitude of the total aerodynamic drag on the tether segments" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="drag.endA" valueReference="242" description="Magnitude of the aerodynamic drag on A" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="drag.endB" valueReference="243" description="Magnitude of the aerodynamic drag on B" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="electrodynamic.force" valueReference="244" description="Magnitude of the total electrodynamic force I dl x B on the tether" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="broken" valueReference="245" description="The tether has severed at a segment whose tension reached tether.breakingTension" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="solver.steps" valueReference="246" description="Accepted internal integrator steps since initialization" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="solver.rejectedSteps" valueReference="247" description="Rejected internal integrator steps (error test or Newton failure) since initialization" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="reel.speed" valueReference="248" description="Payout speed at the reel, positive paying out: the applied reel.rate (zero once retrieval stops at reel.minLength), or the state of a tension-mode reel" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="endA.attitude.w" valueReference="249" description="Attitude quaternion of endA, component w: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="endA.attitude.x" valueReference="250" description="Attitude quaternion of endA, component x: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="endA.attitude.y" valueReference="251" description="Attitude quaternion of endA, component y: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="endA.attitude.z" valueReference="252" description="Attitude quaternion of endA, component z: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="endA.rate.x" valueReference="253" description="Absolute angular velocity of endA, body axis x (what a gyro measures); 0 for a point mass" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="endA.rate.y" valueReference="254" description="Absolute angular velocity of endA, body axis y (what a gyro measures); 0 for a point mass" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="endA.rate.z" valueReference="255" description="Absolute angular velocity of endA, body axis z (what a gyro measures); 0 for a point mass" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="endB.attitude.w" valueReference="256" description="Attitude quaternion of endB, component w: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="endB.attitude.x" valueReference="257" description="Attitude quaternion of endB, component x: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="endB.attitude.y" valueReference="258" description="Attitude quaternion of endB, component y: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="endB.attitude.z" valueReference="259" description="Attitude quaternion of endB, component z: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="endB.rate.x" valueReference="260" description="Absolute angular velocity of endB, body axis x (what a gyro measures); 0 for a point mass" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="endB.rate.y" valueReference="261" description="Absolute angular velocity of endB, body axis y (what a gyro measures); 0 for a point mass" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="endB.rate.z" valueReference="262" description="Absolute angular velocity of endB, body axis z (what a gyro measures); 0 for a point mass" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="shape.radial[1]" valueReference="263" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 0% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="shape.radial[2]" valueReference="264" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 10% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="shape.radial[3]" valueReference="265" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 20% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="shape.radial[4]" valueReference="266" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 30% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="shape.radial[5]" valueReference="267" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 40% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="shape.radial[6]" valueReference="268" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 50% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="shape.radial[7]" valueReference="269" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 60% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="shape.radial[8]" valueReference="270" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 70% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="shape.radial[9]" valueReference="271" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 80% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="shape.radial[10]" valueReference="272" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 90% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="shape.radial[11]" valueReference="273" description="Tether shape: radial position, in the CM&apos;s orbital frame, of the point at 100% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="shape.alongTrack[1]" valueReference="274" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 0% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="shape.alongTrack[2]" valueReference="275" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 10% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="shape.alongTrack[3]" valueReference="276" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 20% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="shape.alongTrack[4]" valueReference="277" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 30% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="shape.alongTrack[5]" valueReference="278" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 40% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="shape.alongTrack[6]" valueReference="279" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 50% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="shape.alongTrack[7]" valueReference="280" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 60% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="shape.alongTrack[8]" valueReference="281" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 70% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="shape.alongTrack[9]" valueReference="282" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 80% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="shape.alongTrack[10]" valueReference="283" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 90% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="shape.alongTrack[11]" valueReference="284" description="Tether shape: alongTrack position, in the CM&apos;s orbital frame, of the point at 100% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="shape.normal[1]" valueReference="285" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 0% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="shape.normal[2]" valueReference="286" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 10% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="shape.normal[3]" valueReference="287" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 20% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="shape.normal[4]" valueReference="288" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 30% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="shape.normal[5]" valueReference="289" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 40% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="shape.normal[6]" valueReference="290" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 50% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="shape.normal[7]" valueReference="291" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 60% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="shape.normal[8]" valueReference="292" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 70% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="shape.normal[9]" valueReference="293" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 80% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="shape.normal[10]" valueReference="294" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 90% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="shape.normal[11]" valueReference="295" description="Tether shape: normal position, in the CM&apos;s orbital frame, of the point at 100% of the unstretched arc length from A, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="modes.period[1]" valueReference="296" description="Undamped natural period 2 pi / abs(lambda) of mode 1 of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="modes.period[2]" valueReference="297" description="Undamped natural period 2 pi / abs(lambda) of mode 2 of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="modes.period[3]" valueReference="298" description="Undamped natural period 2 pi / abs(lambda) of mode 3 of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="modes.period[4]" valueReference="299" description="Undamped natural period 2 pi / abs(lambda) of mode 4 of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="modes.period[5]" valueReference="300" description="Undamped natural period 2 pi / abs(lambda) of mode 5 of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="modes.period[6]" valueReference="301" description="Undamped natural period 2 pi / abs(lambda) of mode 6 of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="modes.period[7]" valueReference="302" description="Undamped natural period 2 pi / abs(lambda) of mode 7 of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="modes.period[8]" valueReference="303" description="Undamped natural period 2 pi / abs(lambda) of mode 8 of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="modes.damping[1]" valueReference="304" description="Damping ratio -Re(lambda) / abs(lambda) of mode 1 (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="modes.damping[2]" valueReference="305" description="Damping ratio -Re(lambda) / abs(lambda) of mode 2 (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="modes.damping[3]" valueReference="306" description="Damping ratio -Re(lambda) / abs(lambda) of mode 3 (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="modes.damping[4]" valueReference="307" description="Damping ratio -Re(lambda) / abs(lambda) of mode 4 (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="modes.damping[5]" valueReference="308" description="Damping ratio -Re(lambda) / abs(lambda) of mode 5 (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="modes.damping[6]" valueReference="309" description="Damping ratio -Re(lambda) / abs(lambda) of mode 6 (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="modes.damping[7]" valueReference="310" description="Damping ratio -Re(lambda) / abs(lambda) of mode 7 (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="modes.damping[8]" valueReference="311" description="Damping ratio -Re(lambda) / abs(lambda) of mode 8 (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="modes.kind[1]" valueReference="312" description="Class of mode 1, from its shape: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="modes.kind[2]" valueReference="313" description="Class of mode 2, from its shape: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="modes.kind[3]" valueReference="314" description="Class of mode 3, from its shape: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="modes.kind[4]" valueReference="315" description="Class of mode 4, from its shape: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="modes.kind[5]" valueReference="316" description="Class of mode 5, from its shape: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="modes.kind[6]" valueReference="317" description="Class of mode 6, from its shape: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="modes.kind[7]" valueReference="318" description="Class of mode 7, from its shape: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="modes.kind[8]" valueReference="319" description="Class of mode 8, from its shape: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="modes.order[1]" valueReference="320" description="Rank of mode 1 by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="modes.order[2]" valueReference="321" description="Rank of mode 2 by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="modes.order[3]" valueReference="322" description="Rank of mode 3 by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="modes.order[4]" valueReference="323" description="Rank of mode 4 by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="modes.order[5]" valueReference="324" description="Rank of mode 5 by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="modes.order[6]" valueReference="325" description="Rank of mode 6 by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="modes.order[7]" valueReference="326" description="Rank of mode 7 by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="modes.order[8]" valueReference="327" description="Rank of mode 8 by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="modes.fastestPeriod" valueReference="328" description="Period of the fastest mode of the linear analysis (the fastest axial wave of the mesh): exact up to 5 segments, beyond a block-Gershgorin bound of the chain, short by up to (pi / (2 N))^2 (3e-3 at 20 segments; the exported model has the exact value); 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="modes.explicitStep" valueReference="329" description="Largest step of the explicit integrator (Dormand-Prince 5(4)) that is stable on every decaying mode of the linear analysis: seed 002 eq. 8 for this system; 0: not available" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="modes.time" valueReference="330" description="Time of the operating point of the last linear analysis" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="tension.peak" valueReference="331" description="Largest segment tension over the last communication step, its start and every internal step included: a snap between communication points shows here, not in tension.max" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="tension.peakTime" valueReference="332" description="Time of tension.peak" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="solver.newtonFailures" valueReference="333" description="Internal step attempts whose Newton iteration failed (implicit method; counted among solver.rejectedSteps) since initialization" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
