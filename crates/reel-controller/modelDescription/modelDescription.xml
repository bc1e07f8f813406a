<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ReelController" guid="{1ef00e21-266b-b106-83fb-562a59757757}" description="Rupp-type tether deployment/retrieval controller for Tether.fmu: a nominal length program integrated inside the FMU (two-body pendulum of varying length, RK4) plus length and speed feedback, commanding the reel tension or rate" author="tether-fmu developers" version="0.1.0" generationTool="tether-fmu reel-controller 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ReelController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="ControlMode">
      <Enumeration>
        <Item name="tension" value="1" description="Command reel.tensionCommand (Tether reel.mode = tension)"/>
        <Item name="rate" value="2" description="Command reel.rate (Tether reel.mode = rate)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Error and fatal status messages (always on)"/>
    <Category name="logStatusWarning" description="Warning and discard status messages (always on)"/>
    <Category name="logEvents" description="FMI calls, state changes and events"/>
    <Category name="logSolver" description="Integrator and solver diagnostics"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10862.0" stepSize="1.0"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="controller.mode" valueReference="1" description="Which command the controller drives: tension (the Rupp law on reel.tensionCommand, for a Tether with reel.mode = tension) or rate (reel.rate = L_p&apos; - rate.gain (L - L_p), for reel.mode = rate); the other output is 0" causality="parameter" variability="fixed">
      <Enumeration declaredType="ControlMode" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="gain.a" valueReference="2" description="Rupp gain a on L_p - L_k" causality="parameter" variability="fixed">
      <Real unit="1" start="4.6"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="gain.b" valueReference="3" description="Rupp gain b on L_p&apos; / Omega" causality="parameter" variability="fixed">
      <Real unit="1" start="3.5"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="gain.c" valueReference="4" description="Rupp gain c on L_k (3: the end state is the gravity-gradient equilibrium 3 m Omega^2 L_k)" causality="parameter" variability="fixed">
      <Real unit="1" start="3.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gain.KL" valueReference="5" description="Length feedback gain K_L on L - L_p" causality="parameter" variability="tunable">
      <Real unit="N/m" start="1.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gain.KV" valueReference="6" description="Speed feedback gain K_V on L&apos; - L_p&apos;" causality="parameter" variability="tunable">
      <Real unit="N.s/m" start="1.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="rate.gain" valueReference="7" description="Rate mode: gain on L - L_p in reel.rate = L_p&apos; - rate.gain (L - L_p)" causality="parameter" variability="tunable">
      <Real unit="1/s" start="0.01"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="program.initialLength" valueReference="8" description="Program length L_p at the start time" causality="parameter" variability="fixed">
      <Real unit="m" start="100.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="program.initialSpeed" valueReference="9" description="Program speed L_p&apos; at the start time, positive paying out" causality="parameter" variability="fixed">
      <Real unit="m/s" start="2.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="program.targetLength" valueReference="10" description="Target length L_k of the deployment; the program then station-keeps there" causality="parameter" variability="fixed">
      <Real unit="m" start="20000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="program.retrieve" valueReference="11" description="Retrieve after station-keeping: from program.retrieveTime on, L_k is program.finalLength" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="program.retrieveTime" valueReference="12" description="Simulation time at which retrieval starts (when program.retrieve)" causality="parameter" variability="fixed">
      <Real unit="s" start="21724.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="program.finalLength" valueReference="13" description="Target length of the retrieval" causality="parameter" variability="fixed">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="program.step" valueReference="14" description="Fixed RK4 step of the program integration (shorter at the end of a communication step and at the retrieval switch)" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="system.massA" valueReference="15" description="Mass of the deployer A" causality="parameter" variability="fixed">
      <Real unit="kg" start="100000.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="system.massB" valueReference="16" description="Mass of the deployed body B" causality="parameter" variability="fixed">
      <Real unit="kg" start="500.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="system.linearDensity" valueReference="17" description="Tether linear density rho: the command&apos;s nominal mass is m_red + rho L_p / 2" causality="parameter" variability="fixed">
      <Real unit="kg/m" start="0.005"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="planet.mu" valueReference="18" description="Gravitational parameter" causality="parameter" variability="fixed">
      <Real unit="m3/s2" start="398600441800000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="planet.radius" valueReference="19" description="Planet radius" causality="parameter" variability="fixed">
      <Real unit="m" start="6378137.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="orbit.altitude" valueReference="20" description="Altitude of the circular orbit: Omega = sqrt(mu / (radius + altitude)^3)" causality="parameter" variability="fixed">
      <Real unit="m" start="300000.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="length.unstretched" valueReference="100" description="Measured deployed length L (Tether&apos;s length.unstretched)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="reel.speed" valueReference="101" description="Measured payout speed L&apos;, positive paying out (Tether&apos;s reel.speed)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tension.A" valueReference="102" description="Measured tension at the reel (Tether&apos;s tension.A); monitored only: tension.error = tension.A - the law&apos;s tension" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="reel.tensionCommand" valueReference="200" description="Tension mode: the Rupp law max(0, m Omega^2 [a (L_p - L_k) + b L_p&apos;/Omega + c L_k] + K_L (L - L_p) + K_V (L&apos; - L_p&apos;)), m = m_red + rho L_p / 2; 0 in rate mode" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="reel.rate" valueReference="201" description="Rate mode: L_p&apos; - rate.gain (L - L_p); 0 in tension mode" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="program.length" valueReference="202" description="Nominal length L_p of the program at the current time" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="program.speed" valueReference="203" description="Nominal speed L_p&apos; of the program" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="program.pitch" valueReference="204" description="In-plane libration angle of the program&apos;s two-body model" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="program.pitchRate" valueReference="205" description="Rate of program.pitch" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="program.tension" valueReference="206" description="Nominal (feedforward) term of the law along the program, m Omega^2 [a (L_p - L_k) + b L_p&apos;/Omega + c L_k]" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="tension.error" valueReference="207" description="tension.A - max(0, the law&apos;s tension) (monitoring, in both modes)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="orbit.rate" valueReference="208" description="Orbit rate Omega = sqrt(planet.mu / (planet.radius + orbit.altitude)^3)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="program.phase" valueReference="209" description="1 deploying to / station-keeping at program.targetLength, 2 retrieving to program.finalLength" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="command.saturated" valueReference="210" description="The law asked for a negative tension, clipped to 0 (a reel cannot push)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
