<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Autopilot" guid="{29845384-d3df-aacb-7147-e5e1c2720577}" description="The glider's autopilot (CGSM, HGSM, steady glide; docs/physics.md section 8) for the plant in guided mode: reads the plant at each communication point, gives the commands of its phase" author="glider-suite" version="0.1.0" license="MIT OR Apache-2.0" generationTool="glider-suite fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="control.movable_mass" valueReference="10" description="Movable-mass position command; under control.pitch_hold the feed-forward of the plant's pitch loop (the trim of the glide)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="control.buoyancy" valueReference="11" description="Buoyancy-engine target as an offset from neutral at the surface (the engine's unit)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="control.pitch_hold" valueReference="12" description="The plant's pitch loop holds control.pitch" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="control.pitch" valueReference="13" description="Pitch setpoint under control.pitch_hold" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="control.surface_hold" valueReference="14" description="Hold the vehicle at rest at the surface (communication, venting for the dive, mission complete)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="control.communication_power" valueReference="15" description="Communication load (energy.communication_energy over energy.communication_time while communicating)" causality="output" variability="discrete" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="phase" valueReference="20" description="Phase: 1 communication, 2 vent, 3 dive, 4 pump, 5 climb, 6 finished, 7 steady glide (the plant's codes)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="cycle.count" valueReference="21" description="Completed cycles" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="cycle.kind" valueReference="22" description="Kind of the last completed cycle (1 surface to surface, 2 descent, 3 yo-yo, 4 surfacing)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="cycle.range" valueReference="23" description="Range (signed) of the last completed cycle, between the interpolated crossings" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="cycle.energy" valueReference="24" description="Energy of the last completed cycle (the plant's energy.total between the crossings)" causality="output" variability="discrete" initial="calculated">
      <Real unit="J"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="cycle.time" valueReference="25" description="Duration of the last completed cycle" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
      <Annotations>
        <Tool name="fmu-runner"><DefinedWhen variable="cycle.count"/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="stalled" valueReference="26" description="A stall (no vertical progress) has been detected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
      <Annotations>
        <Tool name="fmu-runner"><FailsCase/></Tool>
      </Annotations>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="vehicle.preset" valueReference="100" description="Vehicle preset, as the plant's (0 Petrel-L, 1 KMOU, 2 SJTU lab glider, 3 UTP, 4 Leonard-Graver reference): the autopilot resolves its trims, targets and pitch loop from the preset's vehicle model" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="vehicle.wing_case" valueReference="101" description="Seed-001 wing case 1..8 (KMOU preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="autopilot.mode" valueReference="102" description="Strategy, the plant's codes: 1 CGSM, 2 HGSM, 3 steady glide" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="autopilot.max_cycles" valueReference="103" description="Mission length in completed cycles of the kind autopilot.cycle_kind (0 = run on)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="autopilot.cycle_kind" valueReference="104" description="The cycle kind autopilot.max_cycles counts: 0 every completed cycle, else a cycle.kind code" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="autopilot.hgsm_yoyos" valueReference="105" description="HGSM: yo-yos between surfacings" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="3"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="autopilot.dive_pitch" valueReference="110" description="Dive pitch setpoint (negative; the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.5" max="-0.001" start="-0.29670597283903605"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="autopilot.climb_pitch" valueReference="111" description="Climb pitch setpoint (positive; the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.001" max="1.5" start="0.29670597283903605"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="autopilot.dive_depth" valueReference="112" description="Target (bottom) depth of the dive (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1" max="11000" start="1000"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="autopilot.pump_start_above" valueReference="113" description="Start the climb ballast this far above the target depth (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="50"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="autopilot.surface_depth" valueReference="114" description="The climb ends at depth &lt;= this (the preset's value until set)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="autopilot.hgsm_top_depth" valueReference="115" description="HGSM top depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="11000" start="331"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="autopilot.hgsm_turn_margin" valueReference="116" description="HGSM: start the dive ballast this far below the top depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="20"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="energy.communication_energy" valueReference="117" description="Communication energy per surfacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J" min="0" max="10000000" start="1244"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="energy.communication_time" valueReference="118" description="Communication time at the surface" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="300"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
