<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Autopilot" guid="{01ab30c6-baa5-d3c5-65be-acaf65712887}" description="The glider's autopilot (CGSM, HGSM, steady glide; docs/physics.md section 8) for the plant in guided mode: reads the plant at each communication point, gives the commands of its phase" author="glider-suite" version="0.1.0" license="MIT OR Apache-2.0" generationTool="glider-suite fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Autopilot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logCalls" description="Every FMI function call with its arguments (debug)"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20000" stepSize="1"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="position.x" valueReference="0" description="The plant's position.x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="depth" valueReference="1" description="The plant's depth" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="velocity.vertical" valueReference="2" description="The plant's velocity.vertical (over ground, positive down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="engine.offset" valueReference="3" description="The plant's engine.offset (engine state from neutral at the surface, the engine's unit)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="movable_mass.position" valueReference="4" description="The plant's movable_mass.position" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="energy.total" valueReference="5" description="The plant's energy.total" causality="input" variability="continuous">
      <Real unit="J" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="position.y" valueReference="6" description="The plant's position.y (read at a GPS fix only)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="attitude.pitch" valueReference="7" description="The plant's attitude.pitch (which glide the ferry angle is for)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="velocity.water_north" valueReference="8" description="The plant's velocity.water_north (its velocity through the water, which the dead reckoning integrates)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="vehicle.preset_flown" valueReference="40" description="The plant's vehicle.preset_flown, named when vehicle.tag differs from this autopilot's vehicle" causality="input" variability="discrete">
      <Integer start="-1"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="vehicle.wing_case_flown" valueReference="41" description="The plant's vehicle.wing_case_flown, named when vehicle.tag differs" causality="input" variability="discrete">
      <Integer start="-1"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="vehicle.tag" valueReference="42" description="The plant's vehicle.tag: checked at every step against the tag of the vehicle this autopilot resolves, a mismatch fails the step naming both vehicles (0 or -1: not connected, not checked)" causality="input" variability="discrete">
      <Integer start="-1"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="velocity.water_east" valueReference="9" description="The plant's velocity.water_east" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="control.movable_mass" valueReference="10" description="Movable-mass position command; under control.pitch_hold the feed-forward of the plant's pitch loop (the trim of the glide)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="control.buoyancy" valueReference="11" description="Buoyancy-engine target as an offset from neutral at the surface (the engine's unit)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="control.pitch_hold" valueReference="12" description="The plant's pitch loop holds control.pitch" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="control.pitch" valueReference="13" description="Pitch setpoint under control.pitch_hold" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="control.surface_hold" valueReference="14" description="Hold the vehicle at rest at the surface (communication, venting for the dive, mission complete)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="control.communication_power" valueReference="15" description="Communication load (energy.communication_energy over energy.communication_time while communicating)" causality="output" variability="discrete" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="control.heading_hold" valueReference="16" description="Along a route: the plant's heading loop holds control.heading" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="control.heading" valueReference="17" description="Along a route: the heading to hold, the line of sight from the dead-reckoned position corrected by the ferry angle (clockwise from north)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="phase" valueReference="20" description="Phase: 1 communication, 2 vent, 3 dive, 4 pump, 5 climb, 6 finished, 7 steady glide, 8 waiting for the GPS fix at the surface of a route (the plant's codes)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="cycle.count" valueReference="21" description="Completed cycles" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="cycle.kind" valueReference="22" description="Kind of the last completed cycle (1 surface to surface, 2 descent, 3 yo-yo, 4 surfacing)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="cycle.range" valueReference="23" description="Range (signed) of the last completed cycle, between the interpolated crossings" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="cycle.energy" valueReference="24" description="Energy of the last completed cycle (the plant's energy.total between the crossings)" causality="output" variability="discrete" initial="calculated">
      <Real unit="J"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="cycle.time" valueReference="25" description="Duration of the last completed cycle" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="stalled" valueReference="26" description="A stall (no vertical progress) has been detected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
      <Annotations>
        <Tool name="fmu-runner"><FailsCase/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="nav.active" valueReference="27" description="Route: the active waypoint, counted from 0 (nav.count once every one is reached)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="nav.dr_north" valueReference="28" description="Route: the dead-reckoned position north (the GPS fix after a surfacing)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="nav.dr_east" valueReference="29" description="Route: the dead-reckoned position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="nav.current_north" valueReference="30" description="Route: the depth-averaged current north estimated at the last GPS fix (0 before the first)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="nav.current_east" valueReference="31" description="Route: the estimated depth-averaged current east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="nav.fix_count" valueReference="32" description="Route: GPS fixes taken" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="nav.worst_miss" valueReference="33" description="Route: the largest true distance from a waypoint when the autopilot judged it reached by its own position (defined once nav.active &gt; 0)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="nav.active"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="vehicle.preset" valueReference="100" description="Vehicle preset, as the plant's (0 Petrel-L, 1 KMOU, 2 SJTU lab glider, 3 UTP, 4 Leonard-Graver reference): the autopilot resolves its trims, targets and pitch loop from the preset's vehicle model" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="vehicle.wing_case" valueReference="101" description="Seed-001 wing case 1..8 (KMOU preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="autopilot.mode" valueReference="102" description="Strategy, the plant's codes: 1 CGSM, 2 HGSM, 3 steady glide" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="autopilot.max_cycles" valueReference="103" description="Mission length in completed cycles of the kind autopilot.cycle_kind (0 = run on)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="autopilot.cycle_kind" valueReference="104" description="The cycle kind autopilot.max_cycles counts: 0 every completed cycle, else a cycle.kind code" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="autopilot.hgsm_yoyos" valueReference="105" description="HGSM: yo-yos between surfacings" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="3"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="nav.count" valueReference="106" description="Waypoint route (the plant's nav.count, docs/physics.md §18): waypoints nav.north[i], nav.east[i] in use; 0 no route" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="16" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="nav.current_correction" valueReference="107" description="Route: dead-reckon and steer with the current estimated at each GPS fix" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="gps.seed" valueReference="108" description="Route: the seed of the GPS fix errors" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="autopilot.dive_pitch" valueReference="110" description="Dive pitch setpoint (negative; the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.5" max="-0.001" start="-0.29670597283903605"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="autopilot.climb_pitch" valueReference="111" description="Climb pitch setpoint (positive; the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.001" max="1.5" start="0.29670597283903605"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="autopilot.dive_depth" valueReference="112" description="Target (bottom) depth of the dive (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1" max="11000" start="1000"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="autopilot.pump_start_above" valueReference="113" description="Start the climb ballast this far above the target depth (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="50"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="autopilot.surface_depth" valueReference="114" description="The climb ends at depth &lt;= this (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="autopilot.hgsm_top_depth" valueReference="115" description="HGSM top depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="331"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="autopilot.hgsm_turn_margin" valueReference="116" description="HGSM: start the dive ballast this far below the top depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="20"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="energy.communication_energy" valueReference="117" description="Communication energy per surfacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0" max="10000000" start="1244"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="energy.communication_time" valueReference="118" description="Communication time at the surface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="300"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="nav.acceptance_radius" valueReference="120" description="Route: a waypoint is reached when the dead-reckoned position is within this horizontal distance of it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="100"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="nav.lookahead" valueReference="121" description="Route: line-of-sight lookahead along the leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="500"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="nav.patience" valueReference="122" description="Route: the longest without coming closer to the active waypoint; then the step fails naming it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="10800"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="gps.fix_error" valueReference="123" description="Route: the largest horizontal error of a GPS fix" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="10"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="gps.acquisition_time" valueReference="124" description="Route: the time from surfacing to the GPS fix" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="3600" start="60"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="gps.power" valueReference="125" description="Route: the GPS receiver's power while acquiring (the communication load then)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="nav.north[1]" valueReference="200" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="nav.east[1]" valueReference="220" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="nav.north[2]" valueReference="201" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="nav.east[2]" valueReference="221" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="nav.north[3]" valueReference="202" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="nav.east[3]" valueReference="222" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="nav.north[4]" valueReference="203" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="nav.east[4]" valueReference="223" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="nav.north[5]" valueReference="204" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="nav.east[5]" valueReference="224" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="nav.north[6]" valueReference="205" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="nav.east[6]" valueReference="225" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="nav.north[7]" valueReference="206" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="nav.east[7]" valueReference="226" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="nav.north[8]" valueReference="207" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="nav.east[8]" valueReference="227" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="nav.north[9]" valueReference="208" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="nav.east[9]" valueReference="228" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="nav.north[10]" valueReference="209" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="nav.east[10]" valueReference="229" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="nav.north[11]" valueReference="210" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="nav.east[11]" valueReference="230" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="nav.north[12]" valueReference="211" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="nav.east[12]" valueReference="231" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="nav.north[13]" valueReference="212" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="nav.east[13]" valueReference="232" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="nav.north[14]" valueReference="213" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="nav.east[14]" valueReference="233" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="nav.north[15]" valueReference="214" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="nav.east[15]" valueReference="234" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="nav.north[16]" valueReference="215" description="Route: waypoint north of the origin of position.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="nav.east[16]" valueReference="235" description="Route: waypoint east of the origin of position.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
