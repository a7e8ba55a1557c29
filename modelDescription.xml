<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Glider" guid="{c6a50db2-abaa-7d35-87ca-074b833ca92d}" description="Underwater glider in three dimensions (Leonard-Graver equations with a servo-positioned movable mass that also rolls the vehicle, a rudder, lateral hydrodynamics), buoyancy engines (oil bladder, piston, water pump), depth-dependent sea water and hull compression, currents, built-in CGSM/HGSM autopilot and energy model. Default: Petrel-L, CGSM to 1000 m." author="glider-suite contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="glider gen-model-description (fmi2-export)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Glider" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="mL" factor="1000000"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="mL/s" factor="1000000"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.s2">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="N.s2/m">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N.s3/m">
      <BaseUnit kg="1" s="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="0.000001"/>
      <DisplayUnit name="dbar" factor="0.0001"/>
    </Unit>
    <Unit name="1/Pa">
      <BaseUnit kg="-1" m="1" s="2"/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
    <Unit name="degC">
      <BaseUnit K="1" offset="273.15"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="m/J">
      <BaseUnit kg="-1" m="-1" s="2"/>
    </Unit>
    <Unit name="g/kg">
      <BaseUnit/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
    </Unit>
    <Unit name="m/(rad.s)">
      <BaseUnit m="1" s="-1" rad="-1"/>
    </Unit>
    <Unit name="m.s/rad">
      <BaseUnit m="1" s="1" rad="-1"/>
    </Unit>
    <Unit name="mL/m2">
      <BaseUnit m="-2"/>
    </Unit>
    <Unit name="mL/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="deg">
      <BaseUnit rad="1" factor="0.017453292519943295"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logCalls" description="Every FMI function call with its arguments (debug)"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="15000" stepSize="1"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="position.x" valueReference="1" description="North position over ground (inertial x; the position along the track while the glider flies in the vertical plane)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="depth" valueReference="2" description="Depth z (positive down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="attitude.pitch" valueReference="3" description="Pitch angle theta (positive nose up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="attitude.pitch_rate" valueReference="4" description="Pitch rate q" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="flow.speed" valueReference="5" description="Speed relative to the water |v|" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="flow.angle_of_attack" valueReference="6" description="Angle of attack alpha = atan2(v3, v1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="flow.glide_angle" valueReference="7" description="Glide-path angle relative to the water xi = theta - alpha (negative in a dive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="velocity.vertical" valueReference="8" description="dz/dt over ground (positive down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="velocity.horizontal" valueReference="9" description="dx/dt over ground (north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="buoyancy.net" valueReference="10" description="Net buoyancy -m0 g (positive = buoyant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="engine.state" valueReference="11" description="Buoyancy-engine state in the engine unit: oil bladder m3 of external oil, piston m of displacement, water pump kg of ballast water" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="engine.offset" valueReference="12" description="Buoyancy-engine state relative to surface neutral, engine unit" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="movable_mass.position" valueReference="13" description="Movable-mass position r_p1 (body x1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="movable_mass.command" valueReference="14" description="Movable-mass position command in force" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="env.density" valueReference="15" description="Sea-water density at the glider's depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="env.temperature" valueReference="16" description="Sea-water temperature at the glider's depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="degC"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="env.pressure" valueReference="17" description="Absolute pressure at the glider's depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="dbar"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="current.x" valueReference="18" description="Water current at the glider, inertial x north (profile + input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="current.z" valueReference="19" description="Water current at the glider, inertial z (positive down; profile + input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="power.drag" valueReference="20" description="Drag power D*V" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="power.pump" valueReference="21" description="Electrical power of the pump (oil-bladder pump, piston motor or water pump)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="power.valve" valueReference="22" description="Electrical power of the solenoid valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="power.movable_mass" valueReference="23" description="Electrical power of the movable-mass shifter (along x1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="energy.pump" valueReference="24" description="Energy used by the pump since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="energy.valve" valueReference="25" description="Energy used by the valve since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="energy.movable_mass" valueReference="26" description="Attitude energy since the start: the movable-mass shifter's, the roll actuator's and the rudder's (power.movable_mass + power.roll_actuator + power.rudder), or energy.attitude_per_cycle per cycle" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="energy.hotel" valueReference="27" description="Energy used by sensors and control (hotel load) since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="energy.communication" valueReference="28" description="Energy used by communication at the surface since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="energy.total" valueReference="29" description="Total energy used since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="cycle.range" valueReference="30" description="Horizontal range of the last completed cycle: the signed displacement along the track (negative when a current sets the glider back), surface drift included" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="cycle.energy" valueReference="31" description="Energy of the last completed cycle" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="cycle.time" valueReference="32" description="Duration of the last completed cycle" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="range_per_energy" valueReference="33" description="Figure of merit range/energy of the last completed cycle (seed 000 objective), signed like cycle.range" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/J"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="phase" valueReference="34" description="Autopilot phase: 0 external, 1 communication, 2 vent, 3 dive, 4 pump, 5 climb, 6 mission complete, 7 steady glide, 8 waiting for the GPS fix at the surface of a route" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="cycle.count" valueReference="35" description="Completed cycles of every kind" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="cycle.kind" valueReference="36" description="Kind of the last completed cycle: 0 none yet, 1 surface to surface (CGSM), 2 HGSM descent (surface -&gt; bottom -&gt; top depth), 3 HGSM yo-yo (top -&gt; bottom -&gt; top), 4 HGSM surfacing (top -&gt; bottom -&gt; surface, with the communication there)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="yoyo.range" valueReference="37" description="Range (signed) of the last completed HGSM yo-yo (top -&gt; bottom -&gt; top depth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="yoyo.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="yoyo.energy" valueReference="38" description="Energy of the last completed HGSM yo-yo (top -&gt; bottom -&gt; top depth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="yoyo.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="yoyo.time" valueReference="39" description="Duration of the last completed HGSM yo-yo (top -&gt; bottom -&gt; top depth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="yoyo.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="yoyo.range_per_energy" valueReference="40" description="Range per energy of the last completed HGSM yo-yo (top -&gt; bottom -&gt; top depth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/J"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="yoyo.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="surfacing.range" valueReference="41" description="Range (signed) of the last completed HGSM surfacing leg (top -&gt; bottom -&gt; surface, communication included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="surfacing.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="surfacing.energy" valueReference="42" description="Energy of the last completed HGSM surfacing leg (top -&gt; bottom -&gt; surface, communication included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="surfacing.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="surfacing.time" valueReference="43" description="Duration of the last completed HGSM surfacing leg (top -&gt; bottom -&gt; surface, communication included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="surfacing.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="surfacing.range_per_energy" valueReference="44" description="Range per energy of the last completed HGSM surfacing leg (top -&gt; bottom -&gt; surface, communication included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/J"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="surfacing.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="descent.range" valueReference="45" description="Range (signed) of the last completed HGSM descent leg (surface -&gt; bottom -&gt; top depth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="descent.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="descent.energy" valueReference="46" description="Energy of the last completed HGSM descent leg (surface -&gt; bottom -&gt; top depth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="descent.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="descent.time" valueReference="47" description="Duration of the last completed HGSM descent leg (surface -&gt; bottom -&gt; top depth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="descent.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="descent.range_per_energy" valueReference="48" description="Range per energy of the last completed HGSM descent leg (surface -&gt; bottom -&gt; top depth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/J"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="descent.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="deployment.range_per_energy" valueReference="49" description="Range per energy of one deployment: CGSM the last cycle; HGSM a descent leg, autopilot.deployment_yoyos yo-yos and a surfacing leg, from the last completed leg of each kind (defined once each has been flown: deployment.complete)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/J"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="deployment.complete"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="stalled" valueReference="50" description="A stall (no vertical progress) has been detected: the mission cannot be completed" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
      <Annotations>
        <Tool name="fmu-runner"><FailsCase/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="descent.count" valueReference="51" description="Completed HGSM descent legs (the descent.* outputs are defined from the first)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="yoyo.count" valueReference="52" description="Completed HGSM yo-yos (the yoyo.* outputs are defined from the first)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="surfacing.count" valueReference="53" description="Completed HGSM surfacing legs (the surfacing.* outputs are defined from the first)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="deployment.complete" valueReference="54" description="Every leg of one deployment has been flown (deployment.range_per_energy is defined)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="position.y" valueReference="55" description="East position over ground (inertial y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="attitude.roll" valueReference="56" description="Roll angle phi (positive starboard wing down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="attitude.heading" valueReference="57" description="Heading psi, clockwise from north; accumulates over turns (not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="attitude.roll_rate" valueReference="58" description="Roll rate p (body x1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="attitude.yaw_rate" valueReference="59" description="Yaw rate r (body x3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="attitude.turn_rate" valueReference="60" description="Rate of change of the heading dpsi/dt (positive turning to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="flow.sideslip" valueReference="61" description="Sideslip angle beta = asin(v2 / |v|) (positive: the water comes from starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="flow.sway" valueReference="62" description="Sway velocity v2 relative to the water (body x2, toward starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="flow.side_force" valueReference="63" description="Hydrodynamic side force (sideslip and rudder), along the flow frame's side axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="velocity.over_ground" valueReference="64" description="Horizontal speed over ground |(dx/dt, dy/dt)|" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="velocity.course" valueReference="65" description="Course over ground atan2(dy/dt, dx/dt), clockwise from north, in (-pi, pi] (0 at rest)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="roll_actuator.position" valueReference="66" description="Roll-actuator position: rotation of the movable mass about x1 in rad (vehicle.roll_kind = 0; positive carries the mass to port, rolling port wing down) or its lateral shift r_p2 in m (vehicle.roll_kind = 1; positive to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="roll_actuator.command" valueReference="67" description="Roll-actuator command in force: control.roll of the last step clamped to +-vehicle.roll_travel (unit as roll_actuator.position); it differs from control.roll when the command is beyond the travel" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="rudder.angle" valueReference="68" description="Rudder angle (positive turns the nose to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="rudder.command" valueReference="69" description="Rudder command in force: control.rudder of the last step clamped to +-vehicle.rudder_travel (0 on a vehicle without a rudder)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="current.y" valueReference="70" description="Water current at the glider, inertial y east (profile + input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="power.roll_actuator" valueReference="71" description="Electrical power of the roll actuator (booked in energy.movable_mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="power.rudder" valueReference="72" description="Electrical power of the rudder servo (booked in energy.movable_mass)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="heading.gain" valueReference="73" description="Heading loop (designed when control.heading_hold is first set, docs/physics.md §17): roll-actuator command per rad of heading error in the glide flown (dive: nose down), in the roll actuator's unit per rad; 0 before the design" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="heading.turn_gain" valueReference="74" description="Heading loop: the steady turn rate per unit of roll setting at the straight glide flown (dive or climb), the plant's own spirals; its sign says which way the roll turns the vehicle; 0 before the design" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="nav.active" valueReference="75" description="Route: the active waypoint, counted from 0 (nav.count once every one is reached; 0 without a route)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="nav.distance" valueReference="76" description="Route: horizontal distance to the active waypoint (0 without a route or once it is done)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="nav.cross_track" valueReference="77" description="Route: signed distance from the leg to the active waypoint, positive to starboard of it (0 without a route or once it is done)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="heading.time_constant" valueReference="78" description="Heading loop: the time constant the heading closes on its setpoint with; 0 before the design" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="nav.dr_north" valueReference="79" description="Route: the vehicle's own position north (dead-reckoned under water from its velocity through the water and its current estimate; the GPS fix after a surfacing), docs/physics.md §18" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="nav.dr_east" valueReference="80" description="Route: the vehicle's own position east (see nav.dr_north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="nav.current_north" valueReference="81" description="Route: the depth-averaged current north estimated at the last GPS fix, from how far the fix was from the dead reckoning; 0 before the first fix" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="nav.current_east" valueReference="82" description="Route: the estimated depth-averaged current east (see nav.current_north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="vehicle.preset_flown" valueReference="83" description="The vehicle flown: its preset's code (vehicle.preset as resolved), for a controller to check it is configured for the same vehicle" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="vehicle.wing_case_flown" valueReference="84" description="The vehicle flown: its wing case (KMOU's seed-001 cases)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="vehicle.tag" valueReference="85" description="The vehicle flown: a tag of its resolved constants (31 bits of FNV-1a over masses, hull, hydrodynamic and lateral coefficients, engine, shifter, roll actuator, rudder); the same vehicle, the same tag, as the Autopilot FMU resolves it from its preset" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="nav.fix_count" valueReference="86" description="Route: GPS fixes taken (one at each surfacing, after gps.acquisition_time)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="nav.fix_time" valueReference="87" description="Route: when the position was last known (the last GPS fix, or the start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="nav.worst_miss" valueReference="88" description="Route: the largest true horizontal distance from a waypoint at the moment the vehicle judged it reached by its own position (defined once nav.active &gt; 0): the acceptance radius with exact navigation, more by the navigation's error" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="nav.active"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="nav.course" valueReference="89" description="Route: the course the line of sight asks for from the vehicle's own position (clockwise from north); 0 without a route or once it is done" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="nav.ferry_angle" valueReference="90" description="Route: the course less the heading steered, the correction for the estimated current (0 with nav.current_correction false)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="velocity.water_north" valueReference="91" description="Horizontal velocity through the water, north (the ground velocity less the current; 0 held at the surface): what a dead reckoning integrates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="velocity.water_east" valueReference="92" description="Horizontal velocity through the water, east (see velocity.water_north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="control.movable_mass" valueReference="200" description="Movable-mass position command r_p1, used in autopilot.mode = 0 (external) or 4 (guided); clamped to the travel" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="control.buoyancy" valueReference="201" description="Buoyancy-engine command as offset from neutral at the surface in the engine's own unit and sense (oil bladder m3, + = buoyant; piston m, + = heavier; water pump kg, + = heavier; engine.kind_used says which), used in autopilot.mode = 0 or 4 with autopilot.buoyancy_command = 0; clamped to the engine limits. control.net_buoyancy is the same command in kg, one sign for every engine" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="current.added_x" valueReference="202" description="Current added on top of the profile, inertial x (all modes)" causality="input" variability="continuous">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="current.added_z" valueReference="203" description="Current added on top of the profile, inertial z positive down (all modes)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="control.pitch_hold" valueReference="204" description="The plant's pitch loop holds control.pitch on the movable mass, control.movable_mass its feed-forward (autopilot.mode = 0 or 4; the loop is designed for the mission in mode 4, autopilot.kp/ki/kd in mode 0)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="control.pitch" valueReference="205" description="Pitch setpoint under control.pitch_hold (autopilot.mode = 0 or 4)" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="control.surface_hold" valueReference="206" description="Hold the vehicle at rest at the surface (autopilot.mode = 0 or 4): set, it stops the vehicle; cleared, it releases it at rest, at control.pitch under control.pitch_hold" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="control.communication_power" valueReference="207" description="Communication load, booked as communication energy (autopilot.mode = 0 or 4)" causality="input" variability="continuous">
      <Real unit="W" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="control.roll" valueReference="208" description="Roll-actuator command in the actuator's unit: vehicle.roll_kind = 0 rotation of the movable mass in rad (positive carries it to port: port wing down), 1 lateral shift in m (positive to starboard: starboard wing down); all modes; clamped to +-vehicle.roll_travel (roll_actuator.command shows the command in force)" causality="input" variability="continuous">
      <Real min="-3.2" max="3.2" start="0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="control.rudder" valueReference="209" description="Rudder command (positive turns the nose to starboard); all modes; clamped to +-vehicle.rudder_travel (rudder.command shows the command in force; a vehicle without a rudder has travel 0)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-0.8" max="0.8" start="0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="current.added_y" valueReference="210" description="Current added on top of the profile, inertial y east (all modes)" causality="input" variability="continuous">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="control.heading_hold" valueReference="211" description="The plant's heading loop steers the roll actuator toward control.heading, in place of control.roll (all modes; designed for the vehicle when first set; refused with fmi2Error where no loop can be designed)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="control.heading" valueReference="212" description="Heading setpoint under control.heading_hold (clockwise from north)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="vehicle.preset" valueReference="1000" description="Vehicle preset: 0 Petrel-L (seed 000), 1 KMOU (seed 001), 2 SJTU lab glider (seed 002), 3 UTP (seed 004), 4 Leonard-Graver reference. Setting it applies the preset's natural water, solver step and constants; every parameter the host has set explicitly is kept, the others follow the preset" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="vehicle.wing_case" valueReference="1001" description="Seed-001 wing case 1..8 (KMOU preset: hydrodynamic coefficient set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="vehicle.dynamics" valueReference="1002" description="Equations of motion: 0 full (with the shifter's r_p1'' terms), 1 simplified (seed 001 eqs 22-24)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="vehicle.g" valueReference="1003" description="Gravitational acceleration (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.1" max="30" start="9.8"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="vehicle.hull_mass" valueReference="1004" description="Hull mass m_h (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="10000" start="77"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="vehicle.movable_mass" valueReference="1005" description="Movable mass m_mm (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="1000" start="16.5"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="vehicle.trim_mass" valueReference="1006" description="Fixed trim mass m_w (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="1000" start="0.9"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="vehicle.trim_mass_r1" valueReference="1007" description="Trim-mass position, body x1 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="vehicle.trim_mass_r3" valueReference="1008" description="Trim-mass position, body x3 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="vehicle.added_mass_x1" valueReference="1009" description="Added mass m_f1 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="10000" start="2.7374"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="vehicle.added_mass_x3" valueReference="1010" description="Added mass m_f3 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="10000" start="105.1181"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="vehicle.inertia" valueReference="1011" description="Pitch inertia J2 (hull + added) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10000" start="28.2689"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="vehicle.r_p3" valueReference="1012" description="Movable-mass vertical offset r_p3 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0.02"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="vehicle.hull_volume" valueReference="1013" description="Hull volume at the surface V0 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="mL" min="0" max="10" start="0.091"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="vehicle.k_l0" valueReference="1014" description="Lift coefficient K_L0 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="vehicle.k_l" valueReference="1015" description="Lift coefficient K_L per rad (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="604.2496"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="vehicle.k_d0" valueReference="1016" description="Drag coefficient K_D0 of the preset hull (hull.shape scales its hull share) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0" start="9.4546"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="vehicle.k_d" valueReference="1017" description="Drag coefficient K_D per rad2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0" start="553.1856"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="vehicle.k_m0" valueReference="1018" description="Pitch-moment coefficient K_M0 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m" start="0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="vehicle.k_m" valueReference="1019" description="Pitch-moment coefficient K_M per rad (stable hull: negative) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m" start="-311.53"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="vehicle.k_q1" valueReference="1020" description="Linear pitch damping K_q1 (constant part) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="vehicle.k_qv" valueReference="1021" description="Speed-proportional pitch damping K_qV: moment K_qV V q (lifting surfaces, -K_L l^2) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2" start="-160.61399279370642"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="vehicle.k_q2" valueReference="1022" description="Quadratic pitch damping K_q2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="-76.62"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="vehicle.shifter_travel" valueReference="1023" description="Movable-mass travel (+-) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="2" start="0.04"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="vehicle.shifter_speed" valueReference="1024" description="Movable-mass maximum speed v_mm (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="1" start="0.002"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="vehicle.shifter_tau" valueReference="1025" description="Movable-mass smoothing time constant (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="vehicle.shifter_power" valueReference="1026" description="Movable-mass motor power while moving at v_mm (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="1000" start="6"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="engine.kind" valueReference="1027" description="Buoyancy engine: 0 the preset's, 1 oil bladder (volume-varied), 2 piston ballast tank, 3 water ballast pump" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="engine.dive_ballast" valueReference="1028" description="Dive ballast from neutral (seed 000 m_b1), engine unit: oil bladder m3 (1 g of seed-000 oil = 1e-6 m3), piston m, water pump kg (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.00078"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="engine.climb_ballast" valueReference="1029" description="Climb ballast from neutral (seed 000 m_b2), engine unit as engine.dive_ballast (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.00106"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="engine.surfacing_ballast" valueReference="1030" description="HGSM: ballast of the climb that surfaces, lighter than neutral at the surface by this amount (engine.climb_ballast until set); the yo-yo climbs are referenced to neutral at the top depth; negative leaves the glider heavy at the surface" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.00106"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="engine.state_min" valueReference="1031" description="Lower engine-state limit, engine unit (absolute; the piston's is -engine.state_max) (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="engine.state_max" valueReference="1032" description="Upper engine-state limit, engine unit (absolute; the piston's stroke) (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.003"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="engine.valve_flow" valueReference="1033" description="Oil-bladder valve flow (seed 000: 24 mL/s) (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="mL/s" min="0" max="1" start="0.000024"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="engine.valve_power" valueReference="1034" description="Oil-bladder valve power (seed 000: 5 W) (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="1000" start="5"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="engine.pump_flow" valueReference="1035" description="Water-pump flow (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="mL/s" min="0" max="1" start="0.00001"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="engine.pump_power" valueReference="1036" description="Water-pump fixed power P_0 (at full flow, no head), or on a piston its motor power at full speed (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="10000" start="10"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="engine.piston_speed" valueReference="1037" description="Piston speed (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="1" start="0.002"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="engine.piston_mass_per_stroke" valueReference="1038" description="Piston tank rho*pi*r^2 (seed 001: 17.67 kg/m) (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" max="1000" start="17.67"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="engine.piston_mass" valueReference="1039" description="Piston mass m_p (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="engine.piston_r1" valueReference="1040" description="Piston rest position r_pi, body x1 (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="engine.piston_efficiency" valueReference="1041" description="Piston drive efficiency of expelling water against the sea pressure (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.01" max="1" start="1"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="engine.pump_efficiency" valueReference="1042" description="Water-pump efficiency eta in (0, 1]: draining against the sea pressure draws P = P_0 + p Q / eta, taking water in only P_0 (designer: 0.5)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="engine.ballast_r1" valueReference="1043" description="Ballast-water centre, body x1 (weight-varied engines) (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="engine.ballast_r3" valueReference="1044" description="Ballast-water centre, body x3 (weight-varied engines) (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="engine.tau" valueReference="1045" description="Smoothing time constant of the engine rate law (the vehicle's value for the engine in use until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10000" start="2"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="hull.shape" valueReference="1046" description="Seed-003 hull shape: 0 Slocum-like, 1 exponents 1.7/1.7 (-6.8 % hull drag), 2 exponents 1.5/1.5 (-7.2 %); displacement is not re-derived" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="hull.drag_share" valueReference="1047" description="Share of K_D0 due to the hull alone (scaled by the shape's drag ratio)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="hull.compression" valueReference="1048" description="Hull compression: 0 the preset's, 1 rigid, 2 seed-000 fit dV = r1 z^2 + r2 z, 3 generic V0 (1 - eps_p p + eps_T (T - T0))" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="hull.fit_r1" valueReference="1049" description="Compression fit r1 (seed 000: -1.384e-4 mL/m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mL/m2" start="-0.0001384"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="hull.fit_r2" valueReference="1050" description="Compression fit r2 (seed 000: 0.386675 mL/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mL/m" start="0.386675"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="hull.eps_p" valueReference="1051" description="Generic compressibility eps_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" min="-0.00000001" max="0.00000001" start="0.0000000003"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="hull.eps_t" valueReference="1052" description="Generic thermal expansion eps_T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/K" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="hull.t0" valueReference="1053" description="Generic reference temperature T0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-5" max="50" start="20"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="env.water_model" valueReference="1054" description="Sea water: 0 constant (env.constant_density, env.constant_temperature), 1 seed-000 South China Sea fits, 2 TEOS-10 depth table (env.table.*)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="env.constant_density" valueReference="1055" description="Density of the constant water model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="950" max="1100" start="1025"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="env.constant_temperature" valueReference="1056" description="Temperature of the constant water model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="10"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="env.fit_valid_to" valueReference="1057" description="SCS fit: depth beyond which the fit is held (the fit's density peaks at 1000 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="1000"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="env.table.count" valueReference="1058" description="TEOS-10 table: number of rows in use" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="16" start="0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="env.table.depth[1]" valueReference="1059" description="TEOS-10 table depth (increasing) (breakpoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="env.table.depth[2]" valueReference="1060" description="TEOS-10 table depth (increasing) (breakpoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="env.table.depth[3]" valueReference="1061" description="TEOS-10 table depth (increasing) (breakpoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="env.table.depth[4]" valueReference="1062" description="TEOS-10 table depth (increasing) (breakpoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="env.table.depth[5]" valueReference="1063" description="TEOS-10 table depth (increasing) (breakpoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="env.table.depth[6]" valueReference="1064" description="TEOS-10 table depth (increasing) (breakpoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="env.table.depth[7]" valueReference="1065" description="TEOS-10 table depth (increasing) (breakpoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="env.table.depth[8]" valueReference="1066" description="TEOS-10 table depth (increasing) (breakpoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="env.table.depth[9]" valueReference="1067" description="TEOS-10 table depth (increasing) (breakpoint 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="env.table.depth[10]" valueReference="1068" description="TEOS-10 table depth (increasing) (breakpoint 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="env.table.depth[11]" valueReference="1069" description="TEOS-10 table depth (increasing) (breakpoint 11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="env.table.depth[12]" valueReference="1070" description="TEOS-10 table depth (increasing) (breakpoint 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="env.table.depth[13]" valueReference="1071" description="TEOS-10 table depth (increasing) (breakpoint 13)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="env.table.depth[14]" valueReference="1072" description="TEOS-10 table depth (increasing) (breakpoint 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="env.table.depth[15]" valueReference="1073" description="TEOS-10 table depth (increasing) (breakpoint 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="env.table.depth[16]" valueReference="1074" description="TEOS-10 table depth (increasing) (breakpoint 16)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="env.table.temperature[1]" valueReference="1075" description="TEOS-10 table Conservative Temperature (breakpoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="env.table.temperature[2]" valueReference="1076" description="TEOS-10 table Conservative Temperature (breakpoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="env.table.temperature[3]" valueReference="1077" description="TEOS-10 table Conservative Temperature (breakpoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="env.table.temperature[4]" valueReference="1078" description="TEOS-10 table Conservative Temperature (breakpoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="env.table.temperature[5]" valueReference="1079" description="TEOS-10 table Conservative Temperature (breakpoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="env.table.temperature[6]" valueReference="1080" description="TEOS-10 table Conservative Temperature (breakpoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="env.table.temperature[7]" valueReference="1081" description="TEOS-10 table Conservative Temperature (breakpoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="env.table.temperature[8]" valueReference="1082" description="TEOS-10 table Conservative Temperature (breakpoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="env.table.temperature[9]" valueReference="1083" description="TEOS-10 table Conservative Temperature (breakpoint 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="env.table.temperature[10]" valueReference="1084" description="TEOS-10 table Conservative Temperature (breakpoint 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="env.table.temperature[11]" valueReference="1085" description="TEOS-10 table Conservative Temperature (breakpoint 11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="env.table.temperature[12]" valueReference="1086" description="TEOS-10 table Conservative Temperature (breakpoint 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="env.table.temperature[13]" valueReference="1087" description="TEOS-10 table Conservative Temperature (breakpoint 13)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="env.table.temperature[14]" valueReference="1088" description="TEOS-10 table Conservative Temperature (breakpoint 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="env.table.temperature[15]" valueReference="1089" description="TEOS-10 table Conservative Temperature (breakpoint 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="env.table.temperature[16]" valueReference="1090" description="TEOS-10 table Conservative Temperature (breakpoint 16)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="degC" min="-3" max="40" start="0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="env.table.salinity[1]" valueReference="1091" description="TEOS-10 table Absolute Salinity (breakpoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="env.table.salinity[2]" valueReference="1092" description="TEOS-10 table Absolute Salinity (breakpoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="env.table.salinity[3]" valueReference="1093" description="TEOS-10 table Absolute Salinity (breakpoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="env.table.salinity[4]" valueReference="1094" description="TEOS-10 table Absolute Salinity (breakpoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="env.table.salinity[5]" valueReference="1095" description="TEOS-10 table Absolute Salinity (breakpoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="env.table.salinity[6]" valueReference="1096" description="TEOS-10 table Absolute Salinity (breakpoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="env.table.salinity[7]" valueReference="1097" description="TEOS-10 table Absolute Salinity (breakpoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="env.table.salinity[8]" valueReference="1098" description="TEOS-10 table Absolute Salinity (breakpoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="env.table.salinity[9]" valueReference="1099" description="TEOS-10 table Absolute Salinity (breakpoint 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="env.table.salinity[10]" valueReference="1100" description="TEOS-10 table Absolute Salinity (breakpoint 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="env.table.salinity[11]" valueReference="1101" description="TEOS-10 table Absolute Salinity (breakpoint 11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="env.table.salinity[12]" valueReference="1102" description="TEOS-10 table Absolute Salinity (breakpoint 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="env.table.salinity[13]" valueReference="1103" description="TEOS-10 table Absolute Salinity (breakpoint 13)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="env.table.salinity[14]" valueReference="1104" description="TEOS-10 table Absolute Salinity (breakpoint 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="env.table.salinity[15]" valueReference="1105" description="TEOS-10 table Absolute Salinity (breakpoint 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="env.table.salinity[16]" valueReference="1106" description="TEOS-10 table Absolute Salinity (breakpoint 16)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="g/kg" min="0" max="42" start="0"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="current.kind" valueReference="1107" description="Current model: 0 none, 1 uniform (current.uniform_*), 2 depth profile (current.depth[i], current.cx[i], current.cy[i], current.cz[i])" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="current.uniform_x" valueReference="1108" description="Uniform current, inertial x (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="current.uniform_z" valueReference="1109" description="Uniform current, inertial z (positive down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="current.count" valueReference="1110" description="Current profile: number of breakpoints in use" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="8" start="0"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="current.depth[1]" valueReference="1111" description="Current profile depth (increasing) (breakpoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="current.depth[2]" valueReference="1112" description="Current profile depth (increasing) (breakpoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="current.depth[3]" valueReference="1113" description="Current profile depth (increasing) (breakpoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="current.depth[4]" valueReference="1114" description="Current profile depth (increasing) (breakpoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="current.depth[5]" valueReference="1115" description="Current profile depth (increasing) (breakpoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="current.depth[6]" valueReference="1116" description="Current profile depth (increasing) (breakpoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="current.depth[7]" valueReference="1117" description="Current profile depth (increasing) (breakpoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="current.depth[8]" valueReference="1118" description="Current profile depth (increasing) (breakpoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="current.cx[1]" valueReference="1119" description="Current profile inertial x (north) component (breakpoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="current.cx[2]" valueReference="1120" description="Current profile inertial x (north) component (breakpoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="current.cx[3]" valueReference="1121" description="Current profile inertial x (north) component (breakpoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="current.cx[4]" valueReference="1122" description="Current profile inertial x (north) component (breakpoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="current.cx[5]" valueReference="1123" description="Current profile inertial x (north) component (breakpoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="current.cx[6]" valueReference="1124" description="Current profile inertial x (north) component (breakpoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="current.cx[7]" valueReference="1125" description="Current profile inertial x (north) component (breakpoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="current.cx[8]" valueReference="1126" description="Current profile inertial x (north) component (breakpoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="current.cz[1]" valueReference="1127" description="Current profile inertial z component (positive down) (breakpoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="current.cz[2]" valueReference="1128" description="Current profile inertial z component (positive down) (breakpoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="current.cz[3]" valueReference="1129" description="Current profile inertial z component (positive down) (breakpoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="current.cz[4]" valueReference="1130" description="Current profile inertial z component (positive down) (breakpoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="current.cz[5]" valueReference="1131" description="Current profile inertial z component (positive down) (breakpoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="current.cz[6]" valueReference="1132" description="Current profile inertial z component (positive down) (breakpoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="current.cz[7]" valueReference="1133" description="Current profile inertial z component (positive down) (breakpoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="current.cz[8]" valueReference="1134" description="Current profile inertial z component (positive down) (breakpoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="autopilot.mode" valueReference="1135" description="Autopilot: 0 external (actuators follow control.*), 1 CGSM (seed 000), 2 HGSM (seed 000), 3 steady glide at the trim, 4 guided (actuators follow control.*, the plant set up for the mission as in CGSM: its pitch loop designed, a start at rest at neutral at the surface; for an autopilot FMU)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="autopilot.dive_pitch" valueReference="1136" description="Dive pitch setpoint (negative) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5" max="-0.001" start="-0.29670597283903605"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="autopilot.climb_pitch" valueReference="1137" description="Climb pitch setpoint (positive) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.001" max="1.5" start="0.29670597283903605"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="autopilot.dive_depth" valueReference="1138" description="Target (bottom) depth of the dive (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1" max="11000" start="1000"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="autopilot.pump_start_above" valueReference="1139" description="Start the climb ballast this far above the target depth (seed 000: 50 m) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="50"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="autopilot.surface_depth" valueReference="1140" description="The climb ends at depth &lt;= this (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="autopilot.hgsm_top_depth" valueReference="1141" description="HGSM top depth (Petrel-L: 331 m, neutral there)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="331"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="autopilot.hgsm_turn_margin" valueReference="1142" description="HGSM: start the dive ballast this far below the top depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="20"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="autopilot.hgsm_yoyos" valueReference="1143" description="HGSM: yo-yos between surfacings" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="3"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="autopilot.cycle_kind" valueReference="1144" description="The cycle kind autopilot.max_cycles counts: 0 every completed cycle, else a cycle.kind code (1 surface to surface, 2 descent, 3 yo-yo, 4 surfacing)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="autopilot.deployment_yoyos" valueReference="1145" description="Yo-yos of one HGSM deployment between surfacings, for deployment.range_per_energy (designer: 10)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="10"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="autopilot.max_cycles" valueReference="1146" description="Mission length in completed cycles of the kind autopilot.cycle_kind (0 = run on); the run ends where the last one ends, at the surface or at a yo-yo turn" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="autopilot.gains" valueReference="1147" description="Pitch-PID gains: 0 designed for the vehicle from its linearised plant at initialisation (see pitch.kp etc.), 1 the given autopilot.kp/ki/kd" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="autopilot.refuse_unstable" valueReference="1148" description="Refuse at initialisation what the autopilot cannot fly (an unstable or non-recovering pitch loop; an open-loop unstable steady glide); false flies it anyway and the flight envelope ends the run" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="autopilot.kp" valueReference="1149" description="Pitch PID proportional gain on the movable mass (used with autopilot.gains = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/rad" min="0" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="autopilot.ki" valueReference="1150" description="Pitch PID integral gain (used with autopilot.gains = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/(rad.s)" min="0" max="10" start="0.002"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="autopilot.kd" valueReference="1151" description="Pitch PID derivative gain (used with autopilot.gains = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m.s/rad" min="0" max="100" start="0.1"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="autopilot.stall_speed" valueReference="1152" description="Stall detection: vertical speed below this..." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="autopilot.stall_time" valueReference="1153" description="...for longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="600"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="autopilot.steady_glide_climb" valueReference="1154" description="Steady-glide mode glides the climb instead of the dive" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="energy.sensor_power" valueReference="1155" description="Hotel load: sensors + control (seed 000: 0.75 W sea trial, 0.2-3.4 W sweep)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="1000" start="0.75"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="energy.communication_energy" valueReference="1156" description="Communication energy per surfacing (seed 000: 1.244 kJ)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" displayUnit="kJ" min="0" max="10000000" start="1244"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="energy.communication_time" valueReference="1157" description="Communication time at the surface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="300"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="energy.booking" valueReference="1158" description="Buoyancy-engine energy booking: 0 physical (what is pumped and vented), 1 paper (seed 000: m_b1 through the valve, m_b2 through the pump)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="energy.attitude" valueReference="1159" description="Attitude (movable-mass) energy: 0 motor power from the dynamics, 1 a fixed charge per cycle (energy.attitude_per_cycle)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="energy.attitude_per_cycle" valueReference="1160" description="Attitude energy per completed cycle (seed 000: 3.08 kJ per 1000 m cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" displayUnit="kJ" min="0" max="100000000" start="3080"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="init.x" valueReference="1161" description="Initial horizontal position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="init.depth" valueReference="1162" description="Initial depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="0"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="init.on_trim" valueReference="1163" description="Start on the trim of the first glide (else at rest)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="init.pitch_offset" valueReference="1164" description="Release this far off the trim pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="solver.kind" valueReference="1165" description="Integrator: 0 classical RK4 with fixed substeps (solver.step); 1 ROS34PW2, a Rosenbrock W-method with error-controlled steps (solver.tolerance, solver.min_step, solver.max_step) and the autopilot's switches located as events" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="solver.step" valueReference="1166" description="RK4: largest internal substep (each communication step is split into equal substeps no longer than this)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="60" start="0.5"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="solver.tolerance" valueReference="1167" description="Error-controlled integrator: local error tolerance, relative for large state components and absolute in units of each component's scale (1 m, 0.1 rad, 0.1 m/s, 1 cm, the engine's range, 1 J) for small ones; events are located to 1000 s times this" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000000000001" max="0.01" start="0.00001"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="solver.min_step" valueReference="1168" description="Error-controlled integrator: smallest step the error control may take (at most solver.max_step; a step to a communication point or an event may be shorter); needing a shorter one ends the run with fmi2Error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000000001" max="10000" start="0.000001"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="solver.max_step" valueReference="1169" description="Error-controlled integrator: largest step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="10000" start="100"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="envelope.max_pitch" valueReference="1170" description="Flight envelope: |pitch| limit (wrapped pitch), 0 &lt; limit &lt;= pi; leaving the envelope ends the run with fmi2Error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="3.141592653589793" start="1.3089969389957472"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="envelope.max_depth" valueReference="1171" description="Flight envelope: deepest allowed depth (0 = 1.25 x the dive depth in CGSM/HGSM, 11000 m in the external and steady-glide modes)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="envelope.max_speed" valueReference="1172" description="Flight envelope: speed limit through the water" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" start="3"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="envelope.min_depth" valueReference="1173" description="Flight envelope: shallowest allowed depth, &lt; 0 (above the surface; shallower is out of the water)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" max="0" start="-1"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="vehicle.added_mass_x2" valueReference="1174" description="Added mass m_f2 (sway) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="10000" start="100.29534546585415"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="vehicle.inertia_x1" valueReference="1175" description="Roll inertia J1 (hull + added; the movable and offset masses apart) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="10000" start="6.313108313667981"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="vehicle.inertia_x3" valueReference="1176" description="Yaw inertia J3 (hull + added; the movable and offset masses apart) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="10000" start="28.2689"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="vehicle.k_beta" valueReference="1177" description="Side-force coefficient K_beta per rad of sideslip: side force K_beta beta V^2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="-239.29166784874576"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="vehicle.k_mr" valueReference="1178" description="Roll-moment coefficient K_MR per rad of sideslip: moment K_MR beta V^2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m" start="0"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="vehicle.k_my" valueReference="1179" description="Yaw-moment coefficient K_MY per rad of sideslip: moment K_MY beta V^2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m" start="191.43333427899663"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="vehicle.k_db" valueReference="1180" description="Drag coefficient K_Db per rad2 of sideslip: drag K_Db beta^2 V^2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="110.1309490953649"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="vehicle.k_p1" valueReference="1181" description="Roll damping, constant part K_p1: moment (K_p1 + K_pV V + K_pV2 V^2) p (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="vehicle.k_pv" valueReference="1182" description="Roll damping, speed-proportional part K_pV (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2" start="-98.8101581108955"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="vehicle.k_pv2" valueReference="1183" description="Roll damping, speed-squared part K_pV2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m" start="0"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="vehicle.k_r1" valueReference="1184" description="Yaw damping, constant part K_r1: moment (K_r1 + K_rV V + K_rV2 V^2) r (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="0"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="vehicle.k_rv" valueReference="1185" description="Yaw damping, speed-proportional part K_rV (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2" start="-153.1466674231973"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="vehicle.k_rv2" valueReference="1186" description="Yaw damping, speed-squared part K_rV2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m" start="0"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="vehicle.k_fs_delta" valueReference="1187" description="Rudder side-force coefficient K_FSd per rad: side force K_FSd delta V^2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="-0"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="vehicle.k_my_delta" valueReference="1188" description="Rudder yaw-moment coefficient K_MYd per rad: moment K_MYd delta V^2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m" start="0"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="vehicle.k_d_delta" valueReference="1189" description="Rudder drag coefficient K_Dd per rad2: drag K_Dd delta^2 V^2 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0" start="0"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="vehicle.roll_kind" valueReference="1190" description="How the movable mass rolls the vehicle: 0 rotation about the hull axis (an eccentric mass, r_p = (r_p1, -r_p3 sin a, r_p3 cos a); the roll unit rad), 1 lateral shift r_p2 (the roll unit m). The roll unit is that of control.roll, roll_actuator.*, vehicle.roll_travel and vehicle.roll_speed; set vehicle.roll_travel and vehicle.roll_speed with it (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="vehicle.roll_travel" valueReference="1191" description="Roll-actuator travel (+-), roll unit: rad (at most 3.2) for vehicle.roll_kind = 0, m (at most 1) for 1 (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="3.2" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="vehicle.roll_speed" valueReference="1192" description="Roll-actuator maximum speed, roll unit per s (rad/s or m/s) (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="vehicle.roll_tau" valueReference="1193" description="Roll-actuator smoothing time constant (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="vehicle.roll_power" valueReference="1194" description="Roll-actuator motor power while moving at vehicle.roll_speed (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="1000" start="6"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="vehicle.rudder_travel" valueReference="1195" description="Rudder travel (+-); 0 = no rudder (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="0.8" start="0"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="vehicle.rudder_speed" valueReference="1196" description="Rudder maximum rate (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="vehicle.rudder_tau" valueReference="1197" description="Rudder smoothing time constant (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="vehicle.rudder_power" valueReference="1198" description="Rudder servo power while moving at vehicle.rudder_speed (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="current.uniform_y" valueReference="1199" description="Uniform current, inertial y (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="envelope.max_roll" valueReference="1200" description="Flight envelope: |roll| limit (wrapped roll), 0 &lt; limit &lt;= pi; leaving the envelope ends the run with fmi2Error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="3.141592653589793" start="1.3962634015954636"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="envelope.max_turn_rate" valueReference="1201" description="Flight envelope: |heading rate| limit; leaving the envelope ends the run with fmi2Error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0" start="0.5"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="current.cy[1]" valueReference="1202" description="Current profile inertial y (east) component (breakpoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="current.cy[2]" valueReference="1203" description="Current profile inertial y (east) component (breakpoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="current.cy[3]" valueReference="1204" description="Current profile inertial y (east) component (breakpoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="current.cy[4]" valueReference="1205" description="Current profile inertial y (east) component (breakpoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="current.cy[5]" valueReference="1206" description="Current profile inertial y (east) component (breakpoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="current.cy[6]" valueReference="1207" description="Current profile inertial y (east) component (breakpoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="current.cy[7]" valueReference="1208" description="Current profile inertial y (east) component (breakpoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="current.cy[8]" valueReference="1209" description="Current profile inertial y (east) component (breakpoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-5" max="5" start="0"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="nav.count" valueReference="1210" description="Waypoint route (docs/physics.md §18): number of waypoints nav.north[i], nav.east[i] in use, flown in order by a CGSM or HGSM mission on the heading loop; 0 no route. The mission ends at the surfacing after the last is reached" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="16" start="0"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="nav.north[1]" valueReference="1211" description="Waypoint north of the origin of position.x (waypoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="nav.north[2]" valueReference="1212" description="Waypoint north of the origin of position.x (waypoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="nav.north[3]" valueReference="1213" description="Waypoint north of the origin of position.x (waypoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="nav.north[4]" valueReference="1214" description="Waypoint north of the origin of position.x (waypoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="nav.north[5]" valueReference="1215" description="Waypoint north of the origin of position.x (waypoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="nav.north[6]" valueReference="1216" description="Waypoint north of the origin of position.x (waypoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="nav.north[7]" valueReference="1217" description="Waypoint north of the origin of position.x (waypoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="nav.north[8]" valueReference="1218" description="Waypoint north of the origin of position.x (waypoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="nav.north[9]" valueReference="1219" description="Waypoint north of the origin of position.x (waypoint 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="nav.north[10]" valueReference="1220" description="Waypoint north of the origin of position.x (waypoint 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="nav.north[11]" valueReference="1221" description="Waypoint north of the origin of position.x (waypoint 11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="nav.north[12]" valueReference="1222" description="Waypoint north of the origin of position.x (waypoint 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="nav.north[13]" valueReference="1223" description="Waypoint north of the origin of position.x (waypoint 13)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="nav.north[14]" valueReference="1224" description="Waypoint north of the origin of position.x (waypoint 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="nav.north[15]" valueReference="1225" description="Waypoint north of the origin of position.x (waypoint 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="nav.north[16]" valueReference="1226" description="Waypoint north of the origin of position.x (waypoint 16)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="nav.east[1]" valueReference="1227" description="Waypoint east of the origin of position.y (waypoint 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="nav.east[2]" valueReference="1228" description="Waypoint east of the origin of position.y (waypoint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="nav.east[3]" valueReference="1229" description="Waypoint east of the origin of position.y (waypoint 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="nav.east[4]" valueReference="1230" description="Waypoint east of the origin of position.y (waypoint 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="nav.east[5]" valueReference="1231" description="Waypoint east of the origin of position.y (waypoint 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="nav.east[6]" valueReference="1232" description="Waypoint east of the origin of position.y (waypoint 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="nav.east[7]" valueReference="1233" description="Waypoint east of the origin of position.y (waypoint 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="nav.east[8]" valueReference="1234" description="Waypoint east of the origin of position.y (waypoint 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="nav.east[9]" valueReference="1235" description="Waypoint east of the origin of position.y (waypoint 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="nav.east[10]" valueReference="1236" description="Waypoint east of the origin of position.y (waypoint 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="nav.east[11]" valueReference="1237" description="Waypoint east of the origin of position.y (waypoint 11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="nav.east[12]" valueReference="1238" description="Waypoint east of the origin of position.y (waypoint 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="nav.east[13]" valueReference="1239" description="Waypoint east of the origin of position.y (waypoint 13)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="nav.east[14]" valueReference="1240" description="Waypoint east of the origin of position.y (waypoint 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="nav.east[15]" valueReference="1241" description="Waypoint east of the origin of position.y (waypoint 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="nav.east[16]" valueReference="1242" description="Waypoint east of the origin of position.y (waypoint 16)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="nav.acceptance_radius" valueReference="1243" description="A waypoint is reached when the vehicle passes within this horizontal distance of it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="100"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="nav.lookahead" valueReference="1244" description="Line-of-sight guidance: the vehicle steers at the point this far along the leg beyond its own projection onto it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="500"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="nav.patience" valueReference="1245" description="Route: at a GPS fix no closer (by 1 m) to the active waypoint than at a fix longer than this before, the step fails with fmi2Error, naming the waypoint (a current it cannot stem, a waypoint it circles)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="10800"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="init.heading" valueReference="1246" description="Initial heading (clockwise from north); a cycle's range is measured along the heading it began on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="gps.fix_error" valueReference="1247" description="Route: the largest horizontal error of a GPS fix; each fix is off the true position by a point drawn uniformly from the disc of this radius (0: exact fixes), docs/physics.md §18" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="10"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="gps.acquisition_time" valueReference="1248" description="Route: the time from surfacing to the GPS fix, held at the surface and drifting, before the communication" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="3600" start="60"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="gps.power" valueReference="1249" description="Route: the GPS receiver's power while acquiring a fix (booked as communication energy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="gps.seed" valueReference="1250" description="Route: the seed of the GPS fix errors (the same seed, the same errors)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="nav.current_correction" valueReference="1251" description="Route: dead-reckon and steer with the current estimated at each GPS fix (the heading corrected by the ferry angle); false: as if there were no current" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="autopilot.buoyancy_command" valueReference="1252" description="The input that commands the buoyancy engine in autopilot.mode = 0 or 4: 0 control.buoyancy (the engine's own unit and sense), 1 control.net_buoyancy (kg of net buoyancy at the surface, + = buoyant, for every engine)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="control.net_buoyancy" valueReference="213" description="Buoyancy-engine command with autopilot.buoyancy_command = 1 (autopilot.mode = 0 or 4): the net buoyancy at the surface, + = buoyant, the same sign for every engine; the engine is driven to the state that gives it (clamped to its limits). 0 is neutral at the surface" causality="input" variability="continuous">
      <Real unit="kg" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="engine.kind_used" valueReference="3000" description="The buoyancy engine flown: 1 oil bladder, 2 piston ballast tank, 3 water ballast pump (engine.kind resolved: 0 there means the preset's)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="autopilot.heading_gains" valueReference="1253" description="Heading-loop gains (docs/physics.md §17): 0 designed for the vehicle when first needed (see heading.gain), 1 the given autopilot.heading_k_dive/heading_k_climb, checked at initialisation (the closed loop stable and damped at the dive and climb trims) and refused naming the gain if not" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="autopilot.heading_k_dive" valueReference="1254" description="Heading loop: roll-actuator command per rad of heading error in the dive (the actuator's unit per rad; used with autopilot.heading_gains = 1); its sign must be the turn gain's (heading.turn_gain)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="autopilot.heading_k_climb" valueReference="1255" description="Heading loop: roll-actuator command per rad of heading error in the climb (used with autopilot.heading_gains = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="trim.movable_mass" valueReference="3001" description="Trim of the first glide: movable-mass position r_p1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="trim.ballast" valueReference="3002" description="Trim of the first glide: engine state, engine unit" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="trim.pitch" valueReference="3003" description="Trim of the first glide: pitch theta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="trim.angle_of_attack" valueReference="3004" description="Trim of the first glide: angle of attack alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="trim.speed" valueReference="3005" description="Trim of the first glide: speed through the water" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="trim.max_real_eigenvalue" valueReference="3006" description="Trim of the first glide: largest real part of the linearisation's eigenvalues (&gt; 0: unstable)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="trim.stable" valueReference="3007" description="Trim of the first glide is stable (all eigenvalues in the left half-plane)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="pitch.kp" valueReference="3008" description="Pitch PID flown: proportional gain (designed, or autopilot.kp)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/rad"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="pitch.ki" valueReference="3009" description="Pitch PID flown: integral gain" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/(rad.s)"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="pitch.kd" valueReference="3010" description="Pitch PID flown: derivative gain" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m.s/rad"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="pitch.loop_max_real_eigenvalue" valueReference="3011" description="Pitch loop flown: largest real part of its closed-loop eigenvalues at the dive and climb trims (&lt; 0: stable), 1/s" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="solver.step_used" valueReference="3012" description="Solver step: RK4's substep (solver.step, or less where the fastest mode of the trims and the pitch loop needs it for RK4's stability); the error-controlled integrator's last step" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="nav.waypoints" valueReference="1256" description="Waypoint route as text (docs/physics.md §18.2), in place of nav.count and nav.north[i], nav.east[i] (both at once are refused): waypoints separated by ';', each 'north,east' in metres about the origin of position.x, position.y (e.g. '2000,0; 2000,1500'), or after the prefix 'geo:' each 'latitude,longitude' in decimal degrees converted on the flat earth at nav.origin_latitude, nav.origin_longitude (e.g. 'geo: 45.01,-5; 45.01,-4.98'); whitespace allowed around numbers and separators; at most 16 waypoints; empty: no route" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="nav.origin_latitude" valueReference="1257" description="Latitude of the origin of position.x, position.y, in degrees north, for geographic waypoints of nav.waypoints" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-90" max="90" start="0"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="nav.origin_longitude" valueReference="1258" description="Longitude of the origin of position.x, position.y, in degrees east, for geographic waypoints of nav.waypoints" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-180" max="180" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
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
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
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
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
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
      <Unknown index="361"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
