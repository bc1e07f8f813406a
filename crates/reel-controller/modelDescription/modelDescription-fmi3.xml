<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ReelController" instantiationToken="{a0d4a284-e7e6-ea01-3a80-50c64701717f}" description="Rupp-type tether deployment/retrieval controller for Tether.fmu: a nominal length program integrated inside the FMU (two-body pendulum of varying length, RK4) plus length and speed feedback, commanding the reel tension or rate" author="tether-fmu developers" version="0.1.0" generationTool="tether-fmu reel-controller 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ReelController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="ControlMode">
      <Item name="tension" value="1" description="Command reel.tensionCommand (Tether reel.mode = tension)"/>
      <Item name="rate" value="2" description="Command reel.rate (Tether reel.mode = rate)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Error and fatal status messages (always on)"/>
    <Category name="logStatusWarning" description="Warning and discard status messages (always on)"/>
    <Category name="logEvents" description="FMI calls, state changes and events"/>
    <Category name="logSolver" description="Integrator and solver diagnostics"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10862.0" stepSize="1.0"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Enumeration name="controller.mode" valueReference="1" description="Which command the controller drives: tension (the Rupp law on reel.tensionCommand, for a Tether with reel.mode = tension) or rate (reel.rate = L_p&apos; - rate.gain (L - L_p), for reel.mode = rate); the other output is 0" causality="parameter" variability="fixed" declaredType="ControlMode" start="1"/>
    <Float64 name="gain.a" valueReference="2" description="Rupp gain a on L_p - L_k" causality="parameter" variability="fixed" unit="1" start="4.6"/>
    <Float64 name="gain.b" valueReference="3" description="Rupp gain b on L_p&apos; / Omega" causality="parameter" variability="fixed" unit="1" start="3.5"/>
    <Float64 name="gain.c" valueReference="4" description="Rupp gain c on L_k (3: the end state is the gravity-gradient equilibrium 3 m Omega^2 L_k)" causality="parameter" variability="fixed" unit="1" start="3.0"/>
    <Float64 name="gain.KL" valueReference="5" description="Length feedback gain K_L on L - L_p" causality="parameter" variability="tunable" unit="N/m" start="1.0"/>
    <Float64 name="gain.KV" valueReference="6" description="Speed feedback gain K_V on L&apos; - L_p&apos;" causality="parameter" variability="tunable" unit="N.s/m" start="1.0"/>
    <Float64 name="rate.gain" valueReference="7" description="Rate mode: gain on L - L_p in reel.rate = L_p&apos; - rate.gain (L - L_p)" causality="parameter" variability="tunable" unit="1/s" start="0.01"/>
    <Float64 name="program.initialLength" valueReference="8" description="Program length L_p at the start time" causality="parameter" variability="fixed" unit="m" start="100.0"/>
    <Float64 name="program.initialSpeed" valueReference="9" description="Program speed L_p&apos; at the start time, positive paying out" causality="parameter" variability="fixed" unit="m/s" start="2.0"/>
    <Float64 name="program.targetLength" valueReference="10" description="Target length L_k of the deployment; the program then station-keeps there" causality="parameter" variability="fixed" unit="m" start="20000.0"/>
    <Boolean name="program.retrieve" valueReference="11" description="Retrieve after station-keeping: from program.retrieveTime on, L_k is program.finalLength" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="program.retrieveTime" valueReference="12" description="Simulation time at which retrieval starts (when program.retrieve)" causality="parameter" variability="fixed" unit="s" start="21724.0"/>
    <Float64 name="program.finalLength" valueReference="13" description="Target length of the retrieval" causality="parameter" variability="fixed" unit="m" start="1000.0"/>
    <Float64 name="program.step" valueReference="14" description="Fixed RK4 step of the program integration (shorter at the end of a communication step and at the retrieval switch)" causality="parameter" variability="fixed" unit="s" start="1.0"/>
    <Float64 name="system.massA" valueReference="15" description="Mass of the deployer A" causality="parameter" variability="fixed" unit="kg" start="100000.0"/>
    <Float64 name="system.massB" valueReference="16" description="Mass of the deployed body B" causality="parameter" variability="fixed" unit="kg" start="500.0"/>
    <Float64 name="system.linearDensity" valueReference="17" description="Tether linear density rho: the command&apos;s nominal mass is m_red + rho L_p / 2" causality="parameter" variability="fixed" unit="kg/m" start="0.005"/>
    <Float64 name="planet.mu" valueReference="18" description="Gravitational parameter" causality="parameter" variability="fixed" unit="m3/s2" start="398600441800000.0"/>
    <Float64 name="planet.radius" valueReference="19" description="Planet radius" causality="parameter" variability="fixed" unit="m" start="6378137.0"/>
    <Float64 name="orbit.altitude" valueReference="20" description="Altitude of the circular orbit: Omega = sqrt(mu / (radius + altitude)^3)" causality="parameter" variability="fixed" unit="m" start="300000.0"/>
    <Float64 name="length.unstretched" valueReference="100" description="Measured deployed length L (Tether&apos;s length.unstretched)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="reel.speed" valueReference="101" description="Measured payout speed L&apos;, positive paying out (Tether&apos;s reel.speed)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="tension.A" valueReference="102" description="Measured tension at the reel (Tether&apos;s tension.A); monitored only: tension.error = tension.A - the law&apos;s tension" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="reel.tensionCommand" valueReference="200" description="Tension mode: the Rupp law max(0, m Omega^2 [a (L_p - L_k) + b L_p&apos;/Omega + c L_k] + K_L (L - L_p) + K_V (L&apos; - L_p&apos;)), m = m_red + rho L_p / 2; 0 in rate mode" causality="output" variability="continuous" unit="N"/>
    <Float64 name="reel.rate" valueReference="201" description="Rate mode: L_p&apos; - rate.gain (L - L_p); 0 in tension mode" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="program.length" valueReference="202" description="Nominal length L_p of the program at the current time" causality="output" variability="continuous" unit="m"/>
    <Float64 name="program.speed" valueReference="203" description="Nominal speed L_p&apos; of the program" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="program.pitch" valueReference="204" description="In-plane libration angle of the program&apos;s two-body model" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="program.pitchRate" valueReference="205" description="Rate of program.pitch" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="program.tension" valueReference="206" description="Nominal (feedforward) term of the law along the program, m Omega^2 [a (L_p - L_k) + b L_p&apos;/Omega + c L_k]" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tension.error" valueReference="207" description="tension.A - max(0, the law&apos;s tension) (monitoring, in both modes)" causality="output" variability="continuous" unit="N"/>
    <Float64 name="orbit.rate" valueReference="208" description="Orbit rate Omega = sqrt(planet.mu / (planet.radius + orbit.altitude)^3)" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Int32 name="program.phase" valueReference="209" description="1 deploying to / station-keeping at program.targetLength, 2 retrieving to program.finalLength" causality="output" variability="discrete"/>
    <Boolean name="command.saturated" valueReference="210" description="The law asked for a negative tension, clipped to 0 (a reel cannot push)" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="207" dependencies=""/>
    <Output valueReference="208" dependencies=""/>
    <Output valueReference="209" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <InitialUnknown valueReference="200" dependencies=""/>
    <InitialUnknown valueReference="201" dependencies=""/>
    <InitialUnknown valueReference="202" dependencies=""/>
    <InitialUnknown valueReference="203" dependencies=""/>
    <InitialUnknown valueReference="204" dependencies=""/>
    <InitialUnknown valueReference="205" dependencies=""/>
    <InitialUnknown valueReference="206" dependencies=""/>
    <InitialUnknown valueReference="207" dependencies=""/>
    <InitialUnknown valueReference="208" dependencies=""/>
    <InitialUnknown valueReference="209" dependencies=""/>
    <InitialUnknown valueReference="210" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
