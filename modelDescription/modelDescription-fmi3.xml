<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Tether" instantiationToken="{716cbcd3-c489-ab87-c1f0-1c0d541e4501}" description="Extensible, massive space tether between two end bodies in orbit: lumped-mass cable, central/J2/uniform gravity, reel deployment and retrieval, implicit SDIRK4 or explicit Dormand-Prince integration" author="tether-fmu developers" version="0.1.0" generationTool="tether-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Tether" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <EnumerationType name="GravityModel">
      <Item name="central" value="1" description="Point-mass planet with optional J2"/>
      <Item name="uniform" value="2" description="Constant g along -z of a ground frame"/>
    </EnumerationType>
    <EnumerationType name="SolverMethod">
      <Item name="implicit" value="1" description="SDIRK4, L-stable, block-tridiagonal Newton"/>
      <Item name="explicit" value="2" description="Dormand-Prince 5(4)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Error and fatal status messages (always on)"/>
    <Category name="logStatusWarning" description="Warning and discard status messages (always on)"/>
    <Category name="logEvents" description="FMI calls, state changes and events"/>
    <Category name="logSolver" description="Integrator and solver diagnostics"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="5431.2" stepSize="10.0"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="planet.mu" valueReference="1" description="Gravitational parameter" causality="parameter" variability="fixed" unit="m3/s2" start="398600441800000.0"/>
    <Float64 name="planet.radius" valueReference="2" description="Equatorial radius" causality="parameter" variability="fixed" unit="m" start="6378137.0"/>
    <Float64 name="planet.J2" valueReference="3" description="Oblateness coefficient J2; 0 switches it off" causality="parameter" variability="fixed" unit="1" start="0.00108262668"/>
    <Float64 name="planet.rotationRate" valueReference="4" description="Planet rotation rate, for the co-rotating atmosphere and magnetic field" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="7.2921159e-5"/>
    <Enumeration name="gravity.model" valueReference="5" description="Gravity field: central (1) or uniform (2)" causality="parameter" variability="fixed" declaredType="GravityModel" start="1"/>
    <Float64 name="gravity.g" valueReference="6" description="Uniform gravity (uniform model only)" causality="parameter" variability="fixed" unit="m/s2" start="9.80665"/>
    <Float64 name="orbit.altitude" valueReference="7" description="Perigee altitude above a sphere of planet.radius of the CM&apos;s orbit (A&apos;s orbit when endA.fixed)" causality="parameter" variability="fixed" unit="m" start="300000.0"/>
    <Float64 name="orbit.eccentricity" valueReference="8" description="Orbit eccentricity" causality="parameter" variability="fixed" unit="1" start="0.0"/>
    <Float64 name="orbit.inclination" valueReference="9" description="Orbit inclination" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.497419"/>
    <Float64 name="orbit.raan" valueReference="10" description="Right ascension of the ascending node" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="orbit.argPerigee" valueReference="11" description="Argument of perigee" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="orbit.trueAnomaly" valueReference="12" description="True anomaly of the CM (of A when fixed) at t = 0" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="endA.mass" valueReference="13" description="Mass of A at t = 0, including tether still on its reel" causality="parameter" variability="fixed" unit="kg" start="100000.0"/>
    <Float64 name="endB.mass" valueReference="14" description="Mass of B" causality="parameter" variability="fixed" unit="kg" start="500.0"/>
    <Boolean name="endA.fixed" valueReference="15" description="A follows its unperturbed path: its Kepler orbit (central) or the origin (uniform)" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="tether.length" valueReference="16" description="Initial unstretched deployed length" causality="parameter" variability="fixed" unit="m" start="20000.0"/>
    <Float64 name="tether.EA" valueReference="17" description="Axial stiffness" causality="parameter" variability="fixed" unit="N" start="100000.0"/>
    <Float64 name="tether.linearDensity" valueReference="18" description="Mass per unstretched length" causality="parameter" variability="fixed" unit="kg/m" start="0.005"/>
    <Float64 name="tether.damping" valueReference="19" description="Kelvin-Voigt coefficient: damping tension = damping * d(strain)/dt. Default: damping/EA = 2e-3 s, the material time constant of seed 002&apos;s Kevlar (Ka l / (Ke l)), a loss factor of about 0.013 at 1 Hz as measured for aramid fibre" causality="parameter" variability="fixed" unit="N.s" start="200.0"/>
    <Int32 name="tether.segments" valueReference="20" description="Number of segments at t = 0; deployment may insert or remove segments (output segments)" causality="parameter" variability="fixed" min="1" max="100000" start="20"/>
    <Float64 name="init.pitch" valueReference="21" description="Initial in-plane libration angle of the straight tether" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="init.roll" valueReference="22" description="Initial out-of-plane libration angle of the straight tether" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="init.pitchRate" valueReference="23" description="Initial pitch rate relative to the orbital frame" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="init.rollRate" valueReference="24" description="Initial roll rate relative to the orbital frame" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Boolean name="init.deployUp" valueReference="25" description="B starts above A (true) or below" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="init.equilibriumStretch" valueReference="26" description="Segments start at the stretch of the relative equilibrium on the local vertical; false: unstretched" causality="parameter" variability="fixed" start="true"/>
    <Enumeration name="solver.method" valueReference="27" description="Integrator: implicit (1, SDIRK4) or explicit (2, Dormand-Prince 5(4))" causality="parameter" variability="fixed" declaredType="SolverMethod" start="1"/>
    <Float64 name="solver.relTol" valueReference="28" description="Relative tolerance of the integrator; a tolerance given by the importer when it sets up the experiment takes precedence" causality="parameter" variability="tunable" unit="1" start="1e-6"/>
    <Float64 name="reel.minLength" valueReference="29" description="Retrieval stops at this deployed length (a warning is logged once)" causality="parameter" variability="fixed" unit="m" start="10.0"/>
    <Float64 name="reel.segmentLength" valueReference="30" description="Unstretched length of segments inserted or removed at the reel; 0: (deployed length) / tether.segments" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="tether.kappa" valueReference="31" description="Low-tension coefficient of seed 001 eq. 1, strain = -(kappa/T)^2 + T/EA (wrinkles straightening at small tension); 0: bilinear law" causality="parameter" variability="fixed" unit="N" start="0.0"/>
    <Int32 name="atmosphere.model" valueReference="32" description="Atmosphere for aerodynamic drag: none (1) or exponential (2, Vallado table 8-4 after CIRA-72, co-rotating). An Integer rather than an FMI Enumeration so that every importer can set it (OSP libcosim ignores Enumeration variables)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="tether.dragCoefficient" valueReference="33" description="Drag coefficient of the tether, on the velocity component normal to it (free-molecular cylinder: 2.2)" causality="parameter" variability="fixed" unit="1" start="2.2"/>
    <Float64 name="tether.diameter" valueReference="34" description="Tether diameter for drag (TSS-1: 2.5 mm)" causality="parameter" variability="fixed" unit="m" start="0.0025"/>
    <Float64 name="endA.dragCoefficient" valueReference="35" description="Drag coefficient of A" causality="parameter" variability="fixed" unit="1" start="2.2"/>
    <Float64 name="endA.dragArea" valueReference="36" description="Drag reference area of A; 0: no drag on A" causality="parameter" variability="fixed" unit="m2" start="0.0"/>
    <Float64 name="endB.dragCoefficient" valueReference="37" description="Drag coefficient of B" causality="parameter" variability="fixed" unit="1" start="2.2"/>
    <Float64 name="endB.dragArea" valueReference="38" description="Drag reference area of B; 0: no drag on B" causality="parameter" variability="fixed" unit="m2" start="0.0"/>
    <Float64 name="magnetic.B0" valueReference="39" description="Dipole field strength at the magnetic equator on the planet&apos;s surface" causality="parameter" variability="fixed" unit="T" start="3.12e-5"/>
    <Float64 name="magnetic.tilt" valueReference="40" description="Dipole tilt from the spin axis" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="magnetic.tiltLongitude" valueReference="41" description="Inertial longitude of the dipole&apos;s northern end at t = 0; it turns with the planet" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="tether.breakingTension" valueReference="42" description="Tension at which a segment severs (as TSS-1R&apos;s did); 0: unbreakable. Both pieces fly on with their bodies" causality="parameter" variability="fixed" unit="N" start="0.0"/>
    <Int32 name="reel.mode" valueReference="43" description="Reel drive: rate (1, the payout follows reel.rate) or tension (2, reel.tensionCommand brakes the payout, whose speed is a state; the initial speed is reel.rate&apos;s value at initialization). An Integer rather than an FMI Enumeration so that every importer can set it (OSP libcosim ignores Enumeration variables)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="reel.inertia" valueReference="44" description="Equivalent inertia of the reel referred to the tether exit, I_reel / r_reel^2 (tension mode): inertia * d(reel.speed)/dt = tension.A - reel.tensionCommand" causality="parameter" variability="fixed" unit="kg" start="10.0"/>
    <Boolean name="endA.rigid" valueReference="45" description="endA is a rigid body with attitude (inertia, tether attachment offset, gravity-gradient torque, torque inputs) instead of a point mass" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="endA.inertia.xx" valueReference="46" description="Moment of inertia of endA about its centre of mass, body axis x (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed" unit="kg.m2" start="10000000.0"/>
    <Float64 name="endA.inertia.yy" valueReference="47" description="Moment of inertia of endA about its centre of mass, body axis y (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed" unit="kg.m2" start="10000000.0"/>
    <Float64 name="endA.inertia.zz" valueReference="48" description="Moment of inertia of endA about its centre of mass, body axis z (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed" unit="kg.m2" start="10000000.0"/>
    <Float64 name="endA.inertia.xy" valueReference="49" description="Product of inertia of endA: the (x, y) entry of its inertia tensor (-sum m x y)" causality="parameter" variability="fixed" unit="kg.m2" start="0.0"/>
    <Float64 name="endA.inertia.xz" valueReference="50" description="Product of inertia of endA: the (x, z) entry of its inertia tensor (-sum m x z)" causality="parameter" variability="fixed" unit="kg.m2" start="0.0"/>
    <Float64 name="endA.inertia.yz" valueReference="51" description="Product of inertia of endA: the (y, z) entry of its inertia tensor (-sum m y z)" causality="parameter" variability="fixed" unit="kg.m2" start="0.0"/>
    <Float64 name="endA.attachment.x" valueReference="52" description="Tether attachment point of endA from its centre of mass, body axis x (seed 001 Table 1: 10 m for the orbiter)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="endA.attachment.y" valueReference="53" description="Tether attachment point of endA from its centre of mass, body axis y (seed 001 Table 1: 10 m for the orbiter)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="endA.attachment.z" valueReference="54" description="Tether attachment point of endA from its centre of mass, body axis z (seed 001 Table 1: 10 m for the orbiter)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="endA.initialRate.x" valueReference="55" description="Initial angular rate of endA relative to the orbital frame, body axis x; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="endA.initialRate.y" valueReference="56" description="Initial angular rate of endA relative to the orbital frame, body axis y; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="endA.initialRate.z" valueReference="57" description="Initial angular rate of endA relative to the orbital frame, body axis z; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Boolean name="endB.rigid" valueReference="58" description="endB is a rigid body with attitude (inertia, tether attachment offset, gravity-gradient torque, torque inputs) instead of a point mass" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="endB.inertia.xx" valueReference="59" description="Moment of inertia of endB about its centre of mass, body axis x (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed" unit="kg.m2" start="125.0"/>
    <Float64 name="endB.inertia.yy" valueReference="60" description="Moment of inertia of endB about its centre of mass, body axis y (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed" unit="kg.m2" start="125.0"/>
    <Float64 name="endB.inertia.zz" valueReference="61" description="Moment of inertia of endB about its centre of mass, body axis z (default: the seed-001 Table 1 value)" causality="parameter" variability="fixed" unit="kg.m2" start="125.0"/>
    <Float64 name="endB.inertia.xy" valueReference="62" description="Product of inertia of endB: the (x, y) entry of its inertia tensor (-sum m x y)" causality="parameter" variability="fixed" unit="kg.m2" start="0.0"/>
    <Float64 name="endB.inertia.xz" valueReference="63" description="Product of inertia of endB: the (x, z) entry of its inertia tensor (-sum m x z)" causality="parameter" variability="fixed" unit="kg.m2" start="0.0"/>
    <Float64 name="endB.inertia.yz" valueReference="64" description="Product of inertia of endB: the (y, z) entry of its inertia tensor (-sum m y z)" causality="parameter" variability="fixed" unit="kg.m2" start="0.0"/>
    <Float64 name="endB.attachment.x" valueReference="65" description="Tether attachment point of endB from its centre of mass, body axis x (seed 001 Table 1: 0.75 m for the subsatellite)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="endB.attachment.y" valueReference="66" description="Tether attachment point of endB from its centre of mass, body axis y (seed 001 Table 1: 0.75 m for the subsatellite)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="endB.attachment.z" valueReference="67" description="Tether attachment point of endB from its centre of mass, body axis z (seed 001 Table 1: 0.75 m for the subsatellite)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="endB.initialRate.x" valueReference="68" description="Initial angular rate of endB relative to the orbital frame, body axis x; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="endB.initialRate.y" valueReference="69" description="Initial angular rate of endB relative to the orbital frame, body axis y; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="endB.initialRate.z" valueReference="70" description="Initial angular rate of endB relative to the orbital frame, body axis z; the body starts aligned with the CM&apos;s orbital frame (x radial, y along-track, z normal)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Int32 name="solver.maxSteps" valueReference="71" description="Internal step attempts (accepted or rejected) allowed in one communication step before it gives up with a discard status; 0: automatic, 2e6 / (number of nodes) but at least 500 (90 909 for 20 segments), which bounds a hopeless step to seconds of CPU at any mesh size" causality="parameter" variability="tunable" min="0" max="1000000000" start="0"/>
    <Boolean name="analysis.modes" valueReference="72" description="Linear analysis at initialization (and every analysis.interval): the modes of the simulated equations linearised about the current state in the CM orbital frame, outputs modes.*; off by default (it costs about 3.5 ms at 20 segments, 70 ms at 1000)" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="analysis.interval" valueReference="73" description="Simulated time between linear analyses after initialization, at the first communication point at or after each interval (the modes then follow a deployment); 0: at initialization only" causality="parameter" variability="tunable" unit="s" start="0.0"/>
    <String name="analysis.exportFile" valueReference="74" description="MAT-file (MATLAB Level 5: MATLAB load, scipy.io.loadmat) to write the linear model to at analysis.exportTime: A, B, C, D, the names and units of states, inputs and outputs, the operating point and the eigenvalues (docs/linear-analysis.md); empty: none. A path that cannot be written fails the call with an error status" causality="parameter" variability="tunable">
      <Start value=""/>
    </String>
    <Float64 name="analysis.exportTime" valueReference="75" description="When the linear model is written to analysis.exportFile: at the first communication point at or after this time, or at initialization when it is not after the start time" causality="parameter" variability="tunable" unit="s" start="0.0"/>
    <Boolean name="init.trim" valueReference="76" description="Start at the relative equilibrium under the initial inputs, found by a Newton solve of the model&apos;s own equations in the CM orbital frame: the shape curved by the electrodynamic force of tether.current or by drag, the rigid bodies&apos; attitudes, a tension-mode reel&apos;s length at which the tether pulls reel.tensionCommand. If it does not converge (or reel.rate pays out), a warning and the start of init.equilibriumStretch" causality="parameter" variability="fixed" start="false"/>
    <UInt64 name="profile.points" valueReference="77" description="FMI 3.0: points of the arrays tension.profile and shape.*, equally spaced along the unstretched arc length from A to B, both ends included (11: every 10%); set in Configuration Mode. FMI 2.0 has 11, as the numbered outputs tension.profile[1] to [11]" causality="structuralParameter" variability="fixed" min="2" max="1001" start="11"/>
    <UInt64 name="modes.count" valueReference="78" description="FMI 3.0: modes of the linear analysis in the arrays modes.period, modes.damping, modes.kind and modes.order, slowest first; set in Configuration Mode. FMI 2.0 has 8, as the numbered outputs modes.period[1] to [8]" causality="structuralParameter" variability="fixed" min="1" max="48" start="8"/>
    <Float64 name="reel.maxSpeed" valueReference="79" description="Largest payout or retrieval speed of the tension-mode reel: its drive holds reel.speed within +-maxSpeed whatever the tether does (a cut or slack tether is reeled in at this speed at most). Rate mode follows reel.rate as commanded" causality="parameter" variability="fixed" unit="m/s" start="25.0"/>
    <Float64 name="reel.maxAcceleration" valueReference="80" description="Largest payout acceleration of the tension-mode reel, either way: d(reel.speed)/dt = (tension.A - reel.tensionCommand) / reel.inertia, limited to +-maxAcceleration" causality="parameter" variability="fixed" unit="m/s2" start="5.0"/>
    <Float64 name="reel.rate" valueReference="100" description="Rate of change of the unstretched deployed length at A; positive pays out" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="endA.thrust.radial" valueReference="101" description="External force on A, radial component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="endA.thrust.alongTrack" valueReference="102" description="External force on A, along-track component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="endA.thrust.normal" valueReference="103" description="External force on A, orbit-normal component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="endB.thrust.radial" valueReference="104" description="External force on B, radial component in the CM&apos;s orbital frame" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="endB.thrust.alongTrack" valueReference="105" description="External force on B, along-track component in the CM&apos;s orbital frame" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="endB.thrust.normal" valueReference="106" description="External force on B, orbit-normal component in the CM&apos;s orbital frame" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="tether.current" valueReference="107" description="Current in the tether, positive from A towards B; force I dl x B per segment in the dipole field" causality="input" variability="continuous" unit="A" start="0.0"/>
    <Float64 name="reel.tensionCommand" valueReference="108" description="Braking tension of the reel in tension mode (reel.mode = tension), &gt;= 0: the payout accelerates while tension.A exceeds it and slows (or reels in) while it is larger" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="endA.torque.x" valueReference="109" description="Torque on rigid A about its centre of mass, body axis x (ignored unless endA.rigid)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="endA.torque.y" valueReference="110" description="Torque on rigid A about its centre of mass, body axis y (ignored unless endA.rigid)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="endA.torque.z" valueReference="111" description="Torque on rigid A about its centre of mass, body axis z (ignored unless endA.rigid)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="endB.torque.x" valueReference="112" description="Torque on rigid B about its centre of mass, body axis x (ignored unless endB.rigid)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="endB.torque.y" valueReference="113" description="Torque on rigid B about its centre of mass, body axis y (ignored unless endB.rigid)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="endB.torque.z" valueReference="114" description="Torque on rigid B about its centre of mass, body axis z (ignored unless endB.rigid)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="tension.A" valueReference="200" description="Tension in the segment at A&apos;s attachment, damping included" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tension.B" valueReference="201" description="Tension in the segment at B&apos;s attachment, damping included" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tension.max" valueReference="202" description="Largest segment tension" causality="output" variability="continuous" unit="N"/>
    <Float64 name="elongation" valueReference="214" description="length.stretched - length.unstretched" causality="output" variability="continuous" unit="m"/>
    <Float64 name="strain.max" valueReference="215" description="Largest segment strain" causality="output" variability="continuous" unit="1"/>
    <Float64 name="length.unstretched" valueReference="216" description="Deployed unstretched length" causality="output" variability="continuous" unit="m"/>
    <Float64 name="length.stretched" valueReference="217" description="Sum of segment lengths (arc length of the polyline)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="distance" valueReference="218" description="Straight-line distance between the attachment points" causality="output" variability="continuous" unit="m"/>
    <Float64 name="libration.pitch" valueReference="219" description="In-plane libration: atan2(u.t, u.r) of the upward tether line in the CM orbital frame" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="libration.roll" valueReference="220" description="Out-of-plane libration: asin(u.h)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="cm.altitude" valueReference="221" description="Altitude of the system centre of mass (above planet.radius; z under uniform gravity)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="energy.total" valueReference="222" description="Kinetic + gravitational + elastic energy of bodies and deployed tether" causality="output" variability="continuous" unit="J"/>
    <Float64 name="mass.total" valueReference="223" description="End bodies (including tether on the reel) + deployed tether" causality="output" variability="continuous" unit="kg"/>
    <Int32 name="segments" valueReference="224" description="Current number of segments" causality="output" variability="discrete"/>
    <Boolean name="slack" valueReference="225" description="Some segment carries zero tension" causality="output" variability="discrete"/>
    <Float64 name="endA.position.x" valueReference="226" description="Position of endA, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="endA.position.y" valueReference="227" description="Position of endA, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="endA.position.z" valueReference="228" description="Position of endA, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="endA.velocity.x" valueReference="229" description="Velocity of endA, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="endA.velocity.y" valueReference="230" description="Velocity of endA, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="endA.velocity.z" valueReference="231" description="Velocity of endA, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="endB.position.x" valueReference="232" description="Position of endB, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="endB.position.y" valueReference="233" description="Position of endB, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="endB.position.z" valueReference="234" description="Position of endB, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="endB.velocity.x" valueReference="235" description="Velocity of endB, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="endB.velocity.y" valueReference="236" description="Velocity of endB, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="endB.velocity.z" valueReference="237" description="Velocity of endB, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="relative.radial" valueReference="238" description="B relative to A in the system CM&apos;s orbital frame: radial" causality="output" variability="continuous" unit="m"/>
    <Float64 name="relative.alongTrack" valueReference="239" description="B relative to A in the system CM&apos;s orbital frame: alongTrack" causality="output" variability="continuous" unit="m"/>
    <Float64 name="relative.normal" valueReference="240" description="B relative to A in the system CM&apos;s orbital frame: normal" causality="output" variability="continuous" unit="m"/>
    <Float64 name="drag.tether" valueReference="241" description="Magnitude of the total aerodynamic drag on the tether segments" causality="output" variability="continuous" unit="N"/>
    <Float64 name="drag.endA" valueReference="242" description="Magnitude of the aerodynamic drag on A" causality="output" variability="continuous" unit="N"/>
    <Float64 name="drag.endB" valueReference="243" description="Magnitude of the aerodynamic drag on B" causality="output" variability="continuous" unit="N"/>
    <Float64 name="electrodynamic.force" valueReference="244" description="Magnitude of the total electrodynamic force I dl x B on the tether" causality="output" variability="continuous" unit="N"/>
    <Boolean name="broken" valueReference="245" description="The tether has severed at a segment whose tension reached tether.breakingTension" causality="output" variability="discrete"/>
    <Int32 name="solver.steps" valueReference="246" description="Accepted internal integrator steps since initialization" causality="output" variability="discrete"/>
    <Int32 name="solver.rejectedSteps" valueReference="247" description="Rejected internal integrator steps (error test or Newton failure) since initialization" causality="output" variability="discrete"/>
    <Float64 name="reel.speed" valueReference="248" description="Payout speed at the reel, positive paying out: the applied reel.rate (zero once retrieval stops at reel.minLength), or the state of a tension-mode reel" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="endA.attitude.w" valueReference="249" description="Attitude quaternion of endA, component w: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous" unit="1"/>
    <Float64 name="endA.attitude.x" valueReference="250" description="Attitude quaternion of endA, component x: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous" unit="1"/>
    <Float64 name="endA.attitude.y" valueReference="251" description="Attitude quaternion of endA, component y: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous" unit="1"/>
    <Float64 name="endA.attitude.z" valueReference="252" description="Attitude quaternion of endA, component z: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous" unit="1"/>
    <Float64 name="endA.rate.x" valueReference="253" description="Absolute angular velocity of endA, body axis x (what a gyro measures); 0 for a point mass" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="endA.rate.y" valueReference="254" description="Absolute angular velocity of endA, body axis y (what a gyro measures); 0 for a point mass" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="endA.rate.z" valueReference="255" description="Absolute angular velocity of endA, body axis z (what a gyro measures); 0 for a point mass" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="endB.attitude.w" valueReference="256" description="Attitude quaternion of endB, component w: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous" unit="1"/>
    <Float64 name="endB.attitude.x" valueReference="257" description="Attitude quaternion of endB, component x: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous" unit="1"/>
    <Float64 name="endB.attitude.y" valueReference="258" description="Attitude quaternion of endB, component y: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous" unit="1"/>
    <Float64 name="endB.attitude.z" valueReference="259" description="Attitude quaternion of endB, component z: body axes to the CM&apos;s orbital frame (radial, along-track, normal), w &gt;= 0; 1, 0, 0, 0 for a point mass" causality="output" variability="continuous" unit="1"/>
    <Float64 name="endB.rate.x" valueReference="260" description="Absolute angular velocity of endB, body axis x (what a gyro measures); 0 for a point mass" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="endB.rate.y" valueReference="261" description="Absolute angular velocity of endB, body axis y (what a gyro measures); 0 for a point mass" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="endB.rate.z" valueReference="262" description="Absolute angular velocity of endB, body axis z (what a gyro measures); 0 for a point mass" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="modes.fastestPeriod" valueReference="328" description="Period of the fastest mode of the linear analysis (the fastest axial wave of the mesh): exact up to 5 segments, beyond a block-Gershgorin bound of the chain, short by up to (pi / (2 N))^2 (3e-3 at 20 segments; the exported model has the exact value); 0: not available" causality="output" variability="continuous" unit="s"/>
    <Float64 name="modes.explicitStep" valueReference="329" description="Largest step of the explicit integrator (Dormand-Prince 5(4)) that is stable on every decaying mode of the linear analysis: seed 002 eq. 8 for this system; 0: not available" causality="output" variability="continuous" unit="s"/>
    <Float64 name="modes.time" valueReference="330" description="Time of the operating point of the last linear analysis" causality="output" variability="continuous" unit="s"/>
    <Float64 name="tension.peak" valueReference="331" description="Largest segment tension over the last communication step, its start and every internal step included: a snap between communication points shows here, not in tension.max" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tension.peakTime" valueReference="332" description="Time of tension.peak" causality="output" variability="continuous" unit="s"/>
    <Int32 name="solver.newtonFailures" valueReference="333" description="Internal step attempts whose Newton iteration failed (implicit method; counted among solver.rejectedSteps) since initialization" causality="output" variability="discrete"/>
    <Float64 name="tension.profile" valueReference="334" description="Tension at equally spaced points of the unstretched arc length from A, both ends included (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous" unit="N">
      <Dimension valueReference="77"/>
    </Float64>
    <Float64 name="shape.radial" valueReference="335" description="Tether shape: radial positions, in the CM&apos;s orbital frame, of the points of tension.profile, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous" unit="m">
      <Dimension valueReference="77"/>
    </Float64>
    <Float64 name="shape.alongTrack" valueReference="336" description="Tether shape: alongTrack positions, in the CM&apos;s orbital frame, of the points of tension.profile, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous" unit="m">
      <Dimension valueReference="77"/>
    </Float64>
    <Float64 name="shape.normal" valueReference="337" description="Tether shape: normal positions, in the CM&apos;s orbital frame, of the points of tension.profile, relative to the tether&apos;s end at A (piecewise linear between nodes)" causality="output" variability="continuous" unit="m">
      <Dimension valueReference="77"/>
    </Float64>
    <Float64 name="modes.period" valueReference="338" description="Undamped natural periods 2 pi / abs(lambda) of the modes of the linear analysis, slowest first; 0: not available" causality="output" variability="continuous" unit="s">
      <Dimension valueReference="78"/>
    </Float64>
    <Float64 name="modes.damping" valueReference="339" description="Damping ratios -Re(lambda) / abs(lambda) of the modes of modes.period (1 or more: overdamped, negative: divergent)" causality="output" variability="continuous" unit="1">
      <Dimension valueReference="78"/>
    </Float64>
    <Int32 name="modes.kind" valueReference="340" description="Classes of the modes of modes.period, from their shapes: 0 not available, 1 pitch libration, 2 roll libration, 3 longitudinal (the first: bounce), 4 lateral in-plane, 5 lateral out-of-plane, 6 attitude of A, 7 attitude of B, 8 reel" causality="output" variability="discrete">
      <Dimension valueReference="78"/>
    </Int32>
    <Int32 name="modes.order" valueReference="341" description="Ranks of the modes of modes.period by frequency within their class; 0: not available" causality="output" variability="discrete">
      <Dimension valueReference="78"/>
    </Int32>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="216" dependencies=""/>
    <Output valueReference="217" dependencies=""/>
    <Output valueReference="218" dependencies=""/>
    <Output valueReference="219" dependencies=""/>
    <Output valueReference="220" dependencies=""/>
    <Output valueReference="221" dependencies=""/>
    <Output valueReference="222" dependencies=""/>
    <Output valueReference="223" dependencies=""/>
    <Output valueReference="224" dependencies=""/>
    <Output valueReference="225" dependencies=""/>
    <Output valueReference="226" dependencies=""/>
    <Output valueReference="227" dependencies=""/>
    <Output valueReference="228" dependencies=""/>
    <Output valueReference="229" dependencies=""/>
    <Output valueReference="230" dependencies=""/>
    <Output valueReference="231" dependencies=""/>
    <Output valueReference="232" dependencies=""/>
    <Output valueReference="233" dependencies=""/>
    <Output valueReference="234" dependencies=""/>
    <Output valueReference="235" dependencies=""/>
    <Output valueReference="236" dependencies=""/>
    <Output valueReference="237" dependencies=""/>
    <Output valueReference="238" dependencies=""/>
    <Output valueReference="239" dependencies=""/>
    <Output valueReference="240" dependencies=""/>
    <Output valueReference="241" dependencies=""/>
    <Output valueReference="242" dependencies=""/>
    <Output valueReference="243" dependencies=""/>
    <Output valueReference="244" dependencies=""/>
    <Output valueReference="245" dependencies=""/>
    <Output valueReference="246" dependencies=""/>
    <Output valueReference="247" dependencies=""/>
    <Output valueReference="248" dependencies=""/>
    <Output valueReference="249" dependencies=""/>
    <Output valueReference="250" dependencies=""/>
    <Output valueReference="251" dependencies=""/>
    <Output valueReference="252" dependencies=""/>
    <Output valueReference="253" dependencies=""/>
    <Output valueReference="254" dependencies=""/>
    <Output valueReference="255" dependencies=""/>
    <Output valueReference="256" dependencies=""/>
    <Output valueReference="257" dependencies=""/>
    <Output valueReference="258" dependencies=""/>
    <Output valueReference="259" dependencies=""/>
    <Output valueReference="260" dependencies=""/>
    <Output valueReference="261" dependencies=""/>
    <Output valueReference="262" dependencies=""/>
    <Output valueReference="328" dependencies=""/>
    <Output valueReference="329" dependencies=""/>
    <Output valueReference="330" dependencies=""/>
    <Output valueReference="331" dependencies=""/>
    <Output valueReference="332" dependencies=""/>
    <Output valueReference="333" dependencies=""/>
    <Output valueReference="334" dependencies=""/>
    <Output valueReference="335" dependencies=""/>
    <Output valueReference="336" dependencies=""/>
    <Output valueReference="337" dependencies=""/>
    <Output valueReference="338" dependencies=""/>
    <Output valueReference="339" dependencies=""/>
    <Output valueReference="340" dependencies=""/>
    <Output valueReference="341" dependencies=""/>
    <InitialUnknown valueReference="200" dependencies=""/>
    <InitialUnknown valueReference="201" dependencies=""/>
    <InitialUnknown valueReference="202" dependencies=""/>
    <InitialUnknown valueReference="214" dependencies=""/>
    <InitialUnknown valueReference="215" dependencies=""/>
    <InitialUnknown valueReference="216" dependencies=""/>
    <InitialUnknown valueReference="217" dependencies=""/>
    <InitialUnknown valueReference="218" dependencies=""/>
    <InitialUnknown valueReference="219" dependencies=""/>
    <InitialUnknown valueReference="220" dependencies=""/>
    <InitialUnknown valueReference="221" dependencies=""/>
    <InitialUnknown valueReference="222" dependencies=""/>
    <InitialUnknown valueReference="223" dependencies=""/>
    <InitialUnknown valueReference="224" dependencies=""/>
    <InitialUnknown valueReference="225" dependencies=""/>
    <InitialUnknown valueReference="226" dependencies=""/>
    <InitialUnknown valueReference="227" dependencies=""/>
    <InitialUnknown valueReference="228" dependencies=""/>
    <InitialUnknown valueReference="229" dependencies=""/>
    <InitialUnknown valueReference="230" dependencies=""/>
    <InitialUnknown valueReference="231" dependencies=""/>
    <InitialUnknown valueReference="232" dependencies=""/>
    <InitialUnknown valueReference="233" dependencies=""/>
    <InitialUnknown valueReference="234" dependencies=""/>
    <InitialUnknown valueReference="235" dependencies=""/>
    <InitialUnknown valueReference="236" dependencies=""/>
    <InitialUnknown valueReference="237" dependencies=""/>
    <InitialUnknown valueReference="238" dependencies=""/>
    <InitialUnknown valueReference="239" dependencies=""/>
    <InitialUnknown valueReference="240" dependencies=""/>
    <InitialUnknown valueReference="241" dependencies=""/>
    <InitialUnknown valueReference="242" dependencies=""/>
    <InitialUnknown valueReference="243" dependencies=""/>
    <InitialUnknown valueReference="244" dependencies=""/>
    <InitialUnknown valueReference="245" dependencies=""/>
    <InitialUnknown valueReference="246" dependencies=""/>
    <InitialUnknown valueReference="247" dependencies=""/>
    <InitialUnknown valueReference="248" dependencies=""/>
    <InitialUnknown valueReference="249" dependencies=""/>
    <InitialUnknown valueReference="250" dependencies=""/>
    <InitialUnknown valueReference="251" dependencies=""/>
    <InitialUnknown valueReference="252" dependencies=""/>
    <InitialUnknown valueReference="253" dependencies=""/>
    <InitialUnknown valueReference="254" dependencies=""/>
    <InitialUnknown valueReference="255" dependencies=""/>
    <InitialUnknown valueReference="256" dependencies=""/>
    <InitialUnknown valueReference="257" dependencies=""/>
    <InitialUnknown valueReference="258" dependencies=""/>
    <InitialUnknown valueReference="259" dependencies=""/>
    <InitialUnknown valueReference="260" dependencies=""/>
    <InitialUnknown valueReference="261" dependencies=""/>
    <InitialUnknown valueReference="262" dependencies=""/>
    <InitialUnknown valueReference="328" dependencies=""/>
    <InitialUnknown valueReference="329" dependencies=""/>
    <InitialUnknown valueReference="330" dependencies=""/>
    <InitialUnknown valueReference="331" dependencies=""/>
    <InitialUnknown valueReference="332" dependencies=""/>
    <InitialUnknown valueReference="333" dependencies=""/>
    <InitialUnknown valueReference="334" dependencies=""/>
    <InitialUnknown valueReference="335" dependencies=""/>
    <InitialUnknown valueReference="336" dependencies=""/>
    <InitialUnknown valueReference="337" dependencies=""/>
    <InitialUnknown valueReference="338" dependencies=""/>
    <InitialUnknown valueReference="339" dependencies=""/>
    <InitialUnknown valueReference="340" dependencies=""/>
    <InitialUnknown valueReference="341" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
