<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tether" guid="{c53693cb-89af-7266-98bb-06c75c989121}" description="Extensible, massive space tether between two end bodies in orbit: lumped-mass cable, central/J2/uniform gravity, reel deployment and retrieval, implicit SDIRK4 or explicit Dormand-Prince integration" author="tether-fmu developers" version="0.1.0" generationTool="tether-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Tether" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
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
    <SimpleType name="AtmosphereModel">
      <Enumeration>
        <Item name="none" value="1" description="No aerodynamic drag"/>
        <Item name="exponential" value="2" description="Piecewise-exponential density, Vallado table 8-4 (CIRA-72), co-rotating"/>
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
    <ScalarVariable name="solver.relTol" valueReference="28" description="Relative tolerance of the integrator; a tolerance given to fmi2SetupExperiment takes precedence" causality="parameter" variability="tunable">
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
    <ScalarVariable name="atmosphere.model" valueReference="32" description="Atmosphere for aerodynamic drag: none (1) or exponential (2, Vallado table 8-4 after CIRA-72, co-rotating)" causality="parameter" variability="fixed">
      <Enumeration declaredType="AtmosphereModel" start="1"/>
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
    <ScalarVariable name="reel.rate" valueReference="100" description="Rate of change of the unstretched deployed length at A; positive pays out" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="endA.thrust.radial" valueReference="101" description="External force on A, radial component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="endA.thrust.alongTrack" valueReference="102" description="External force on A, along-track component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="endA.thrust.normal" valueReference="103" description="External force on A, orbit-normal component in the CM&apos;s orbital frame (ignored when endA.fixed)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="endB.thrust.radial" valueReference="104" description="External force on B, radial component in the CM&apos;s orbital frame" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="endB.thrust.alongTrack" valueReference="105" description="External force on B, along-track component in the CM&apos;s orbital frame" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="endB.thrust.normal" valueReference="106" description="External force on B, orbit-normal component in the CM&apos;s orbital frame" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="tether.current" valueReference="107" description="Current in the tether, positive from A towards B; force I dl x B per segment in the dipole field" causality="input" variability="continuous">
      <Real unit="A" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="tension.A" valueReference="200" description="Tension in the segment at A&apos;s attachment, damping included" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="tension.B" valueReference="201" description="Tension in the segment at B&apos;s attachment, damping included" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="tension.max" valueReference="202" description="Largest segment tension" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="tension.profile[1]" valueReference="203" description="Tension at 0% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="tension.profile[2]" valueReference="204" description="Tension at 10% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="tension.profile[3]" valueReference="205" description="Tension at 20% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="tension.profile[4]" valueReference="206" description="Tension at 30% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="tension.profile[5]" valueReference="207" description="Tension at 40% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="tension.profile[6]" valueReference="208" description="Tension at 50% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="tension.profile[7]" valueReference="209" description="Tension at 60% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="tension.profile[8]" valueReference="210" description="Tension at 70% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="tension.profile[9]" valueReference="211" description="Tension at 80% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="tension.profile[10]" valueReference="212" description="Tension at 90% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="tension.profile[11]" valueReference="213" description="Tension at 100% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="elongation" valueReference="214" description="length.stretched - length.unstretched" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="strain.max" valueReference="215" description="Largest segment strain" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="length.unstretched" valueReference="216" description="Deployed unstretched length" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="length.stretched" valueReference="217" description="Sum of segment lengths (arc length of the polyline)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="distance" valueReference="218" description="Straight-line distance between the attachment points" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="libration.pitch" valueReference="219" description="In-plane libration: atan2(u.t, u.r) of the upward tether line in the CM orbital frame" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="libration.roll" valueReference="220" description="Out-of-plane libration: asin(u.h)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="cm.altitude" valueReference="221" description="Altitude of the system centre of mass (above planet.radius; z under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="energy.total" valueReference="222" description="Kinetic + gravitational + elastic energy of bodies and deployed tether" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="mass.total" valueReference="223" description="End bodies (including tether on the reel) + deployed tether" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="segments" valueReference="224" description="Current number of segments" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="slack" valueReference="225" description="Some segment carries zero tension" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="endA.position.x" valueReference="226" description="Position of endA, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="endA.position.y" valueReference="227" description="Position of endA, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="endA.position.z" valueReference="228" description="Position of endA, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="endA.velocity.x" valueReference="229" description="Velocity of endA, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="endA.velocity.y" valueReference="230" description="Velocity of endA, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="endA.velocity.z" valueReference="231" description="Velocity of endA, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="endB.position.x" valueReference="232" description="Position of endB, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="endB.position.y" valueReference="233" description="Position of endB, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="endB.position.z" valueReference="234" description="Position of endB, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="endB.velocity.x" valueReference="235" description="Velocity of endB, x (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="endB.velocity.y" valueReference="236" description="Velocity of endB, y (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="endB.velocity.z" valueReference="237" description="Velocity of endB, z (ECI; ground frame under uniform gravity)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="relative.radial" valueReference="238" description="B relative to A in the system CM&apos;s orbital frame: radial" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="relative.alongTrack" valueReference="239" description="B relative to A in the system CM&apos;s orbital frame: alongTrack" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="relative.normal" valueReference="240" description="B relative to A in the system CM&apos;s orbital frame: normal" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="drag.tether" valueReference="241" description="Magnitude of the total aerodynamic drag on the tether segments" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="drag.endA" valueReference="242" description="Magnitude of the aerodynamic drag on A" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="drag.endB" valueReference="243" description="Magnitude of the aerodynamic drag on B" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="electrodynamic.force" valueReference="244" description="Magnitude of the total electrodynamic force I dl x B on the tether" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="broken" valueReference="245" description="The tether has severed at a segment whose tension reached tether.breakingTension" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="solver.steps" valueReference="246" description="Accepted internal integrator steps since initialization" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="solver.rejectedSteps" valueReference="247" description="Rejected internal integrator steps (error test or Newton failure) since initialization" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
