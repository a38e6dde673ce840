<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DronePlant" guid="{a3a613bf-6c32-543e-bee3-9204eaa4a70b}"
  description="aerowrench drone plant: ODE rigid body driven by rotor thrusts through the design's allocation matrix, rotor lag and delay (on rotor speed or thrust), wall contact through a tool bar with a force/torque sensor, measurement noise and disturbance"
  author="aerowrench" version="0.1.0" generationTool="aerowrench"
  copyright="Copyright 2026 the aerowrench authors"
  license="Apache-2.0: https://www.apache.org/licenses/LICENSE-2.0 (the LICENSE file of the aerowrench sources)"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DronePlant" needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false"
    maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="1"/>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N/(m.s)"><BaseUnit kg="1" s="-3"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/(rad.s)"><BaseUnit kg="1" m="2" s="-3" rad="-1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="aerowrench.PackagedDesign" description="a design packaged in the FMU: resources/designs/&lt;name&gt;.json, or default: resources/design.json">
      <Enumeration>
        <Item name="default" value="0" description="resources/design.json (the same as park_kim_optimised)"/>
        <Item name="park_kim_isotropic" value="1" description="resources/designs/park_kim_isotropic.json"/>
        <Item name="park_kim_optimised" value="2" description="resources/designs/park_kim_optimised.json"/>
        <Item name="park_kim_table1" value="3" description="resources/designs/park_kim_table1.json"/>
        <Item name="tognon_n7_nonoptimised" value="4" description="resources/designs/tognon_n7_nonoptimised.json"/>
        <Item name="tognon_n7_nonoptimised_unsaturated" value="5" description="resources/designs/tognon_n7_nonoptimised_unsaturated.json"/>
        <Item name="tognon_n7_optimised" value="6" description="resources/designs/tognon_n7_optimised.json"/>
        <Item name="tognon_n7_paper" value="7" description="resources/designs/tognon_n7_paper.json"/>
        <Item name="tognon_n8_fault_tolerant" value="8" description="resources/designs/tognon_n8_fault_tolerant.json"/>
        <Item name="tognon_n8_min_worst_failure_cond" value="9" description="resources/designs/tognon_n8_min_worst_failure_cond.json"/>
        <Item name="tognon_n8_optimised" value="10" description="resources/designs/tognon_n8_optimised.json"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="instantiation, initialisation and design loading"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logStatusError" description="errors (always logged)"/>
    <Category name="logStatusFatal" description="fatal errors (always logged)"/>
    <Category name="logCalls" description="every fmi2 call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="25.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="thrust_cmd[1]" valueReference="0" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 1">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[2]" valueReference="1" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 2">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[3]" valueReference="2" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 3">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[4]" valueReference="3" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 4">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[5]" valueReference="4" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 5">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[6]" valueReference="5" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 6">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[7]" valueReference="6" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 7">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[8]" valueReference="7" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 8">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[9]" valueReference="8" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 9">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[10]" valueReference="9" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 10">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[11]" valueReference="10" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 11">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[12]" valueReference="11" causality="input" variability="continuous"
      description="rotor thrust command; channels beyond the design's rotor count are ignored, component 12">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_force_W[1]" valueReference="12" causality="input" variability="continuous"
      description="external force on the body, world frame, applied at disturbance_point_B, component 1">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_force_W[2]" valueReference="13" causality="input" variability="continuous"
      description="external force on the body, world frame, applied at disturbance_point_B, component 2">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_force_W[3]" valueReference="14" causality="input" variability="continuous"
      description="external force on the body, world frame, applied at disturbance_point_B, component 3">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_point_B[1]" valueReference="15" causality="input" variability="continuous"
      description="body-frame point where disturbance_force_W acts (from the centre of mass), component 1">
      <Real unit="m" start="0.0" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_point_B[2]" valueReference="16" causality="input" variability="continuous"
      description="body-frame point where disturbance_force_W acts (from the centre of mass), component 2">
      <Real unit="m" start="0.0" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_point_B[3]" valueReference="17" causality="input" variability="continuous"
      description="body-frame point where disturbance_force_W acts (from the centre of mass), component 3">
      <Real unit="m" start="0.0" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="design" valueReference="18" causality="parameter" variability="fixed"
      description="design JSON path (absolute, or relative to resources/); empty = the packaged_design">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="packaged_design" valueReference="162" causality="parameter" variability="fixed"
      description="the packaged design loaded when the design parameter is empty">
      <Enumeration declaredType="aerowrench.PackagedDesign" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="physics_step" valueReference="19" causality="parameter" variability="fixed"
      description="ODE physics step; a communication step is split into physics steps on the grid k physics_step from the start, with a shorter part where it ends between two grid points">
      <Real unit="s" start="0.001" min="1e-6" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="motor_time_constant" valueReference="20" causality="parameter" variability="fixed"
      description="first-order rotor lag time constant (0 = ideal motor)">
      <Real unit="s" start="0.0" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="motor_delay" valueReference="21" causality="parameter" variability="fixed"
      description="rotor command transport delay, rounded to whole physics steps">
      <Real unit="s" start="0.0" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="motor_model" valueReference="122" causality="parameter" variability="fixed"
      description="what motor_time_constant and motor_delay act on: 0 = the commanded rotor speed omega = sqrt(thrust_cmd / c_f), clipped to the thrust limits first, with thrust c_f omega^2 (Tognon &amp; Franchi tech. report Sec. D, E); 1 = the commanded thrust">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="fault_rotor[1]" valueReference="126" causality="parameter" variability="fixed"
      description="rotor the fault slot acts on (1..rotor_count; 0 = slot unused), component 1">
      <Integer start="0" min="0" max="12"/>
    </ScalarVariable>
    <ScalarVariable name="fault_rotor[2]" valueReference="127" causality="parameter" variability="fixed"
      description="rotor the fault slot acts on (1..rotor_count; 0 = slot unused), component 2">
      <Integer start="0" min="0" max="12"/>
    </ScalarVariable>
    <ScalarVariable name="fault_rotor[3]" valueReference="128" causality="parameter" variability="fixed"
      description="rotor the fault slot acts on (1..rotor_count; 0 = slot unused), component 3">
      <Integer start="0" min="0" max="12"/>
    </ScalarVariable>
    <ScalarVariable name="fault_rotor[4]" valueReference="129" causality="parameter" variability="fixed"
      description="rotor the fault slot acts on (1..rotor_count; 0 = slot unused), component 4">
      <Integer start="0" min="0" max="12"/>
    </ScalarVariable>
    <ScalarVariable name="fault_start[1]" valueReference="130" causality="parameter" variability="fixed"
      description="simulation time from which the fault slot's fault acts: on every physics step that starts at or after it (a time before the start time acts from the start), component 1">
      <Real unit="s" start="0.0" min="0" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="fault_start[2]" valueReference="131" causality="parameter" variability="fixed"
      description="simulation time from which the fault slot's fault acts: on every physics step that starts at or after it (a time before the start time acts from the start), component 2">
      <Real unit="s" start="0.0" min="0" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="fault_start[3]" valueReference="132" causality="parameter" variability="fixed"
      description="simulation time from which the fault slot's fault acts: on every physics step that starts at or after it (a time before the start time acts from the start), component 3">
      <Real unit="s" start="0.0" min="0" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="fault_start[4]" valueReference="133" causality="parameter" variability="fixed"
      description="simulation time from which the fault slot's fault acts: on every physics step that starts at or after it (a time before the start time acts from the start), component 4">
      <Real unit="s" start="0.0" min="0" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="fault_kind[1]" valueReference="134" causality="parameter" variability="fixed"
      description="kind of the fault slot's fault: 0 = none, 1 = stopped (thrust and rotor speed 0), 2 = stuck at fault_stuck_thrust whatever the command, 3 = loss of effectiveness (thrust = fault_effectiveness x the healthy thrust), component 1">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="fault_kind[2]" valueReference="135" causality="parameter" variability="fixed"
      description="kind of the fault slot's fault: 0 = none, 1 = stopped (thrust and rotor speed 0), 2 = stuck at fault_stuck_thrust whatever the command, 3 = loss of effectiveness (thrust = fault_effectiveness x the healthy thrust), component 2">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="fault_kind[3]" valueReference="136" causality="parameter" variability="fixed"
      description="kind of the fault slot's fault: 0 = none, 1 = stopped (thrust and rotor speed 0), 2 = stuck at fault_stuck_thrust whatever the command, 3 = loss of effectiveness (thrust = fault_effectiveness x the healthy thrust), component 3">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="fault_kind[4]" valueReference="137" causality="parameter" variability="fixed"
      description="kind of the fault slot's fault: 0 = none, 1 = stopped (thrust and rotor speed 0), 2 = stuck at fault_stuck_thrust whatever the command, 3 = loss of effectiveness (thrust = fault_effectiveness x the healthy thrust), component 4">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="fault_stuck_thrust[1]" valueReference="138" causality="parameter" variability="fixed"
      description="thrust of a stuck rotor (fault_kind 2), within the rotor's thrust limits, component 1">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="fault_stuck_thrust[2]" valueReference="139" causality="parameter" variability="fixed"
      description="thrust of a stuck rotor (fault_kind 2), within the rotor's thrust limits, component 2">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="fault_stuck_thrust[3]" valueReference="140" causality="parameter" variability="fixed"
      description="thrust of a stuck rotor (fault_kind 2), within the rotor's thrust limits, component 3">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="fault_stuck_thrust[4]" valueReference="141" causality="parameter" variability="fixed"
      description="thrust of a stuck rotor (fault_kind 2), within the rotor's thrust limits, component 4">
      <Real unit="N" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="fault_effectiveness[1]" valueReference="142" causality="parameter" variability="fixed"
      description="thrust over the healthy thrust of a rotor with a loss of effectiveness (fault_kind 3), component 1">
      <Real unit="1" start="1.0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="fault_effectiveness[2]" valueReference="143" causality="parameter" variability="fixed"
      description="thrust over the healthy thrust of a rotor with a loss of effectiveness (fault_kind 3), component 2">
      <Real unit="1" start="1.0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="fault_effectiveness[3]" valueReference="144" causality="parameter" variability="fixed"
      description="thrust over the healthy thrust of a rotor with a loss of effectiveness (fault_kind 3), component 3">
      <Real unit="1" start="1.0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="fault_effectiveness[4]" valueReference="145" causality="parameter" variability="fixed"
      description="thrust over the healthy thrust of a rotor with a loss of effectiveness (fault_kind 3), component 4">
      <Real unit="1" start="1.0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="mass_scale" valueReference="123" causality="parameter" variability="fixed"
      description="true body mass over the design's mass (a model error: the controller uses the design's)">
      <Real unit="1" start="1.0" min="0.01" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_scale" valueReference="124" causality="parameter" variability="fixed"
      description="true body inertia over the design's inertia (a model error: the controller uses the design's)">
      <Real unit="1" start="1.0" min="0.01" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="com_offset_B[1]" valueReference="158" causality="parameter" variability="fixed"
      description="true centre of mass minus the design's centre, body frame, component 1 (a model error: the controller puts it at the centre; the pose outputs stay the centre's); |com_offset_B| &lt;= 1 m">
      <Real unit="m" start="0.0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="com_offset_B[2]" valueReference="159" causality="parameter" variability="fixed"
      description="true centre of mass minus the design's centre, body frame, component 2 (a model error: the controller puts it at the centre; the pose outputs stay the centre's); |com_offset_B| &lt;= 1 m">
      <Real unit="m" start="0.0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="com_offset_B[3]" valueReference="160" causality="parameter" variability="fixed"
      description="true centre of mass minus the design's centre, body frame, component 3 (a model error: the controller puts it at the centre; the pose outputs stay the centre's); |com_offset_B| &lt;= 1 m">
      <Real unit="m" start="0.0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_direction_error" valueReference="161" causality="parameter" variability="fixed"
      description="every rotor's true direction is the design's turned by this angle about an axis perpendicular to it, drawn from seed (a model error: the controller uses the design's directions)">
      <Real unit="rad" start="0.0" min="0" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="wall_enabled" valueReference="22" causality="parameter" variability="fixed"
      description="a static wall is present">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="wall_distance" valueReference="23" causality="parameter" variability="fixed"
      description="distance of the wall plane from the initial position along -wall_normal_W">
      <Real unit="m" start="1.0" min="0" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="wall_normal_W[1]" valueReference="24" causality="parameter" variability="fixed"
      description="outward wall normal (from the wall toward the drone), world frame, component 1">
      <Real unit="1" start="-1.0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wall_normal_W[2]" valueReference="25" causality="parameter" variability="fixed"
      description="outward wall normal (from the wall toward the drone), world frame, component 2">
      <Real unit="1" start="0.0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wall_normal_W[3]" valueReference="26" causality="parameter" variability="fixed"
      description="outward wall normal (from the wall toward the drone), world frame, component 3">
      <Real unit="1" start="0.0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wall_stiffness" valueReference="27" causality="parameter" variability="fixed"
      description="contact stiffness">
      <Real unit="N/m" start="100000.0" min="1" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="wall_damping" valueReference="28" causality="parameter" variability="fixed"
      description="contact damping">
      <Real unit="N.s/m" start="1000.0" min="0" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="wall_friction" valueReference="29" causality="parameter" variability="fixed"
      description="Coulomb friction coefficient">
      <Real unit="1" start="0.5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="tool_enabled" valueReference="30" causality="parameter" variability="fixed"
      description="the tool bar with its force/torque sensor is present">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="tool_offset_B[1]" valueReference="31" causality="parameter" variability="fixed"
      description="tool tip centre from the design's centre (the centre of mass unless com_offset_B is set), body frame, component 1">
      <Real unit="m" start="0.6" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="tool_offset_B[2]" valueReference="32" causality="parameter" variability="fixed"
      description="tool tip centre from the design's centre (the centre of mass unless com_offset_B is set), body frame, component 2">
      <Real unit="m" start="0.0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="tool_offset_B[3]" valueReference="33" causality="parameter" variability="fixed"
      description="tool tip centre from the design's centre (the centre of mass unless com_offset_B is set), body frame, component 3">
      <Real unit="m" start="0.0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="tool_tip_radius" valueReference="34" causality="parameter" variability="fixed"
      description="radius of the spherical tool tip">
      <Real unit="m" start="0.02" min="1e-4" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="ft_force_sigma" valueReference="35" causality="parameter" variability="fixed"
      description="force/torque sensor force noise standard deviation">
      <Real unit="N" start="0.0" min="0" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="ft_torque_sigma" valueReference="36" causality="parameter" variability="fixed"
      description="force/torque sensor torque noise standard deviation">
      <Real unit="N.m" start="0.0" min="0" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="ft_filter_time_constant" valueReference="37" causality="parameter" variability="fixed"
      description="force/torque sensor low-pass time constant (0 = none)">
      <Real unit="s" start="0.0" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="noise_position_sigma" valueReference="38" causality="parameter" variability="fixed"
      description="measured position noise standard deviation">
      <Real unit="m" start="0.0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="noise_velocity_sigma" valueReference="39" causality="parameter" variability="fixed"
      description="measured velocity noise standard deviation">
      <Real unit="m/s" start="0.0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="noise_attitude_sigma" valueReference="40" causality="parameter" variability="fixed"
      description="measured attitude noise standard deviation (body rotation vector, per axis)">
      <Real unit="rad" start="0.0" min="0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="noise_angular_velocity_sigma" valueReference="41" causality="parameter" variability="fixed"
      description="measured angular velocity noise standard deviation">
      <Real unit="rad/s" start="0.0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="42" causality="parameter" variability="fixed"
      description="seed of the noise generator and of the axes of rotor_direction_error">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="initial_p_W[1]" valueReference="43" causality="parameter" variability="fixed"
      description="initial position of the centre of mass, world frame, component 1">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="initial_p_W[2]" valueReference="44" causality="parameter" variability="fixed"
      description="initial position of the centre of mass, world frame, component 2">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="initial_p_W[3]" valueReference="45" causality="parameter" variability="fixed"
      description="initial position of the centre of mass, world frame, component 3">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="initial_q_WB[1]" valueReference="46" causality="parameter" variability="fixed"
      description="initial attitude quaternion body to world (w, x, y, z), component 1">
      <Real unit="1" start="1.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="initial_q_WB[2]" valueReference="47" causality="parameter" variability="fixed"
      description="initial attitude quaternion body to world (w, x, y, z), component 2">
      <Real unit="1" start="0.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="initial_q_WB[3]" valueReference="48" causality="parameter" variability="fixed"
      description="initial attitude quaternion body to world (w, x, y, z), component 3">
      <Real unit="1" start="0.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="initial_q_WB[4]" valueReference="49" causality="parameter" variability="fixed"
      description="initial attitude quaternion body to world (w, x, y, z), component 4">
      <Real unit="1" start="0.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_count" valueReference="50" causality="calculatedParameter" variability="fixed"
      description="number of rotors of the design (live thrust channels)">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="design_fingerprint" valueReference="125" causality="output" variability="discrete"
      description="fingerprint of the design's physical content (n, mass, gravity, inertia, rotor positions, directions, spins, drag ratios, thrust limits and coefficients; design_fingerprint.hpp), in [1, 2^31 - 1], constant over the run: connect it to the controller's design_fingerprint">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="p_W[1]" valueReference="51" causality="output" variability="continuous"
      description="measured position of the centre of mass, world frame, component 1">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_W[2]" valueReference="52" causality="output" variability="continuous"
      description="measured position of the centre of mass, world frame, component 2">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_W[3]" valueReference="53" causality="output" variability="continuous"
      description="measured position of the centre of mass, world frame, component 3">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_W[1]" valueReference="54" causality="output" variability="continuous"
      description="measured velocity, world frame, component 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_W[2]" valueReference="55" causality="output" variability="continuous"
      description="measured velocity, world frame, component 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_W[3]" valueReference="56" causality="output" variability="continuous"
      description="measured velocity, world frame, component 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_WB[1]" valueReference="57" causality="output" variability="continuous"
      description="measured attitude quaternion body to world (w, x, y, z), component 1">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_WB[2]" valueReference="58" causality="output" variability="continuous"
      description="measured attitude quaternion body to world (w, x, y, z), component 2">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_WB[3]" valueReference="59" causality="output" variability="continuous"
      description="measured attitude quaternion body to world (w, x, y, z), component 3">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_WB[4]" valueReference="60" causality="output" variability="continuous"
      description="measured attitude quaternion body to world (w, x, y, z), component 4">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="omega_B[1]" valueReference="61" causality="output" variability="continuous"
      description="measured angular velocity, body frame, component 1">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_B[2]" valueReference="62" causality="output" variability="continuous"
      description="measured angular velocity, body frame, component 2">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_B[3]" valueReference="63" causality="output" variability="continuous"
      description="measured angular velocity, body frame, component 3">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="true_p_W[1]" valueReference="64" causality="output" variability="continuous"
      description="true position of the centre of mass, world frame, component 1">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="true_p_W[2]" valueReference="65" causality="output" variability="continuous"
      description="true position of the centre of mass, world frame, component 2">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="true_p_W[3]" valueReference="66" causality="output" variability="continuous"
      description="true position of the centre of mass, world frame, component 3">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="true_v_W[1]" valueReference="67" causality="output" variability="continuous"
      description="true velocity, world frame, component 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="true_v_W[2]" valueReference="68" causality="output" variability="continuous"
      description="true velocity, world frame, component 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="true_v_W[3]" valueReference="69" causality="output" variability="continuous"
      description="true velocity, world frame, component 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="true_q_WB[1]" valueReference="70" causality="output" variability="continuous"
      description="true attitude quaternion body to world (w, x, y, z), component 1">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="true_q_WB[2]" valueReference="71" causality="output" variability="continuous"
      description="true attitude quaternion body to world (w, x, y, z), component 2">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="true_q_WB[3]" valueReference="72" causality="output" variability="continuous"
      description="true attitude quaternion body to world (w, x, y, z), component 3">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="true_q_WB[4]" valueReference="73" causality="output" variability="continuous"
      description="true attitude quaternion body to world (w, x, y, z), component 4">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="true_omega_B[1]" valueReference="74" causality="output" variability="continuous"
      description="true angular velocity, body frame, component 1">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="true_omega_B[2]" valueReference="75" causality="output" variability="continuous"
      description="true angular velocity, body frame, component 2">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="true_omega_B[3]" valueReference="76" causality="output" variability="continuous"
      description="true angular velocity, body frame, component 3">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ft_force_B[1]" valueReference="77" causality="output" variability="continuous"
      description="force/torque sensor: force the tool exerts on the environment, body frame, component 1">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ft_force_B[2]" valueReference="78" causality="output" variability="continuous"
      description="force/torque sensor: force the tool exerts on the environment, body frame, component 2">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ft_force_B[3]" valueReference="79" causality="output" variability="continuous"
      description="force/torque sensor: force the tool exerts on the environment, body frame, component 3">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ft_torque_B[1]" valueReference="80" causality="output" variability="continuous"
      description="force/torque sensor: torque the tool exerts on the environment about the bar root, body frame, component 1">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="ft_torque_B[2]" valueReference="81" causality="output" variability="continuous"
      description="force/torque sensor: torque the tool exerts on the environment about the bar root, body frame, component 2">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="ft_torque_B[3]" valueReference="82" causality="output" variability="continuous"
      description="force/torque sensor: torque the tool exerts on the environment about the bar root, body frame, component 3">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[1]" valueReference="83" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 1">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[2]" valueReference="84" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 2">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[3]" valueReference="85" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 3">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[4]" valueReference="86" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 4">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[5]" valueReference="87" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 5">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[6]" valueReference="88" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 6">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[7]" valueReference="89" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 7">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[8]" valueReference="90" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 8">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[9]" valueReference="91" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 9">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[10]" valueReference="92" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 10">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[11]" valueReference="93" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 11">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[12]" valueReference="94" causality="output" variability="continuous"
      description="actual rotor thrust (0 beyond the rotor count), component 12">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[1]" valueReference="95" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 1">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[2]" valueReference="96" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 2">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[3]" valueReference="97" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 3">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[4]" valueReference="98" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 4">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[5]" valueReference="99" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 5">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[6]" valueReference="100" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 6">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[7]" valueReference="101" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 7">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[8]" valueReference="102" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 8">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[9]" valueReference="103" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 9">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[10]" valueReference="104" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 10">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[11]" valueReference="105" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 11">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[12]" valueReference="106" causality="output" variability="continuous"
      description="rotor speed from T = c_f omega^2 (0 beyond the rotor count), component 12">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[1]" valueReference="146" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 1">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[2]" valueReference="147" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 2">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[3]" valueReference="148" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 3">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[4]" valueReference="149" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 4">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[5]" valueReference="150" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 5">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[6]" valueReference="151" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 6">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[7]" valueReference="152" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 7">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[8]" valueReference="153" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 8">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[9]" valueReference="154" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 9">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[10]" valueReference="155" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 10">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[11]" valueReference="156" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 11">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[12]" valueReference="157" causality="output" variability="continuous"
      description="true rotor health: 1 healthy, 0 stopped or stuck, fault_effectiveness for a loss of effectiveness (0 beyond the rotor count), component 12">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="body_force_B[1]" valueReference="107" causality="output" variability="continuous"
      description="rotor force F_1 T over the last physics step, body frame, component 1">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="body_force_B[2]" valueReference="108" causality="output" variability="continuous"
      description="rotor force F_1 T over the last physics step, body frame, component 2">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="body_force_B[3]" valueReference="109" causality="output" variability="continuous"
      description="rotor force F_1 T over the last physics step, body frame, component 3">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="body_torque_B[1]" valueReference="110" causality="output" variability="continuous"
      description="rotor torque F_2 T over the last physics step, body frame, component 1">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="body_torque_B[2]" valueReference="111" causality="output" variability="continuous"
      description="rotor torque F_2 T over the last physics step, body frame, component 2">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="body_torque_B[3]" valueReference="112" causality="output" variability="continuous"
      description="rotor torque F_2 T over the last physics step, body frame, component 3">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="in_contact" valueReference="113" causality="output" variability="discrete"
      description="the tool tip touched the wall in the last physics step">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="time" valueReference="114" causality="independent" variability="continuous"
      description="simulation time">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_start" valueReference="115" causality="parameter" variability="fixed"
      description="the disturbance inputs act from this time on (Tognon tech. report Sec. F: 2 s)">
      <Real unit="s" start="0.0" min="-1e30" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_end" valueReference="116" causality="parameter" variability="fixed"
      description="the disturbance inputs act until this time (Tognon tech. report Sec. F: 10 s)">
      <Real unit="s" start="1e30" min="-1e30" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="divergence_max_distance" valueReference="117" causality="parameter" variability="fixed"
      description="the plant reports divergence (fmi2Error) when |p_W - p0| exceeds this">
      <Real unit="m" start="1e4" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="divergence_max_speed" valueReference="118" causality="parameter" variability="fixed"
      description="the plant reports divergence (fmi2Error) when |v_W| exceeds this">
      <Real unit="m/s" start="1e3" min="0" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="divergence_max_angular_speed" valueReference="119" causality="parameter" variability="fixed"
      description="the plant reports divergence (fmi2Error) when |omega_B| exceeds this">
      <Real unit="rad/s" start="1e4" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="divergence_max_contact_force" valueReference="120" causality="parameter" variability="fixed"
      description="the plant reports a contact explosion (fmi2Error) when the wall force exceeds this">
      <Real unit="N" start="1e5" min="0" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="divergence_max_penetration" valueReference="121" causality="parameter" variability="fixed"
      description="the plant reports a contact explosion (fmi2Error) when the tool tip is deeper than this inside the wall">
      <Real unit="m" start="0.05" min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
