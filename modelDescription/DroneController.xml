<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DroneController" guid="{26ea319b-3bc4-546d-864e-c02c0c698360}"
  description="aerowrench flight controller: built-in or external reference, pose or hybrid wrench/pose controller, control allocation to rotor thrust commands; computes once per communication step from the inputs at its start"
  author="aerowrench" version="0.1.0" generationTool="aerowrench"
  copyright="Copyright 2026 the aerowrench authors"
  license="Apache-2.0: https://www.apache.org/licenses/LICENSE-2.0 (the LICENSE file of the aerowrench sources)"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DroneController" needsExecutionTool="false"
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
    <SimpleType name="aerowrench.Controller" description="wrench controller">
      <Enumeration>
        <Item name="pose" value="1" description="Tognon eq. 18"/>
        <Item name="hybrid" value="2" description="Park &amp; Kim eqs. 25-29"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="aerowrench.Allocator" description="control allocation">
      <Enumeration>
        <Item name="pseudo_inverse" value="1" description="u = F+ w"/>
        <Item name="null_space_shift" value="2" description="u = F+ w + lambda b (Tognon Problem 2)"/>
        <Item name="bounded_min_norm" value="3" description="least-norm u within the rotor limits"/>
        <Item name="weighted_least_squares" value="4" description="prioritised weighted least squares"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="aerowrench.Reference" description="built-in reference">
      <Enumeration>
        <Item name="hover" value="1" description="hold hover_p_W, hover_q_WB"/>
        <Item name="park_kim_contact" value="2" description="Park &amp; Kim Sec. IV-B contact force profile"/>
        <Item name="tognon_trajectory" value="3" description="Tognon &amp; Franchi Sec. VII trajectory"/>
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
    <ScalarVariable name="p_W[1]" valueReference="0" causality="input" variability="continuous"
      description="measured position of the centre of mass, world frame, component 1">
      <Real unit="m" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="p_W[2]" valueReference="1" causality="input" variability="continuous"
      description="measured position of the centre of mass, world frame, component 2">
      <Real unit="m" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="p_W[3]" valueReference="2" causality="input" variability="continuous"
      description="measured position of the centre of mass, world frame, component 3">
      <Real unit="m" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="v_W[1]" valueReference="3" causality="input" variability="continuous"
      description="measured velocity, world frame, component 1">
      <Real unit="m/s" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="v_W[2]" valueReference="4" causality="input" variability="continuous"
      description="measured velocity, world frame, component 2">
      <Real unit="m/s" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="v_W[3]" valueReference="5" causality="input" variability="continuous"
      description="measured velocity, world frame, component 3">
      <Real unit="m/s" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="q_WB[1]" valueReference="6" causality="input" variability="continuous"
      description="measured attitude quaternion body to world (w, x, y, z), component 1">
      <Real unit="1" start="1.0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="q_WB[2]" valueReference="7" causality="input" variability="continuous"
      description="measured attitude quaternion body to world (w, x, y, z), component 2">
      <Real unit="1" start="0.0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="q_WB[3]" valueReference="8" causality="input" variability="continuous"
      description="measured attitude quaternion body to world (w, x, y, z), component 3">
      <Real unit="1" start="0.0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="q_WB[4]" valueReference="9" causality="input" variability="continuous"
      description="measured attitude quaternion body to world (w, x, y, z), component 4">
      <Real unit="1" start="0.0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="omega_B[1]" valueReference="10" causality="input" variability="continuous"
      description="measured angular velocity, body frame, component 1">
      <Real unit="rad/s" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="omega_B[2]" valueReference="11" causality="input" variability="continuous"
      description="measured angular velocity, body frame, component 2">
      <Real unit="rad/s" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="omega_B[3]" valueReference="12" causality="input" variability="continuous"
      description="measured angular velocity, body frame, component 3">
      <Real unit="rad/s" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="ft_force_B[1]" valueReference="13" causality="input" variability="continuous"
      description="force/torque sensor: force the tool exerts on the environment, body frame, component 1">
      <Real unit="N" start="0.0" min="-1e8" max="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="ft_force_B[2]" valueReference="14" causality="input" variability="continuous"
      description="force/torque sensor: force the tool exerts on the environment, body frame, component 2">
      <Real unit="N" start="0.0" min="-1e8" max="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="ft_force_B[3]" valueReference="15" causality="input" variability="continuous"
      description="force/torque sensor: force the tool exerts on the environment, body frame, component 3">
      <Real unit="N" start="0.0" min="-1e8" max="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="ft_torque_B[1]" valueReference="16" causality="input" variability="continuous"
      description="force/torque sensor: torque the tool exerts on the environment, body frame, component 1">
      <Real unit="N.m" start="0.0" min="-1e8" max="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="ft_torque_B[2]" valueReference="17" causality="input" variability="continuous"
      description="force/torque sensor: torque the tool exerts on the environment, body frame, component 2">
      <Real unit="N.m" start="0.0" min="-1e8" max="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="ft_torque_B[3]" valueReference="18" causality="input" variability="continuous"
      description="force/torque sensor: torque the tool exerts on the environment, body frame, component 3">
      <Real unit="N.m" start="0.0" min="-1e8" max="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="use_external_reference" valueReference="19" causality="input" variability="discrete"
      description="use the ext_* inputs instead of the built-in reference">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="ext_p_W[1]" valueReference="20" causality="input" variability="continuous"
      description="external reference position, world frame, component 1">
      <Real unit="m" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="ext_p_W[2]" valueReference="21" causality="input" variability="continuous"
      description="external reference position, world frame, component 2">
      <Real unit="m" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="ext_p_W[3]" valueReference="22" causality="input" variability="continuous"
      description="external reference position, world frame, component 3">
      <Real unit="m" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="ext_v_W[1]" valueReference="23" causality="input" variability="continuous"
      description="external reference velocity, world frame, component 1">
      <Real unit="m/s" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_v_W[2]" valueReference="24" causality="input" variability="continuous"
      description="external reference velocity, world frame, component 2">
      <Real unit="m/s" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_v_W[3]" valueReference="25" causality="input" variability="continuous"
      description="external reference velocity, world frame, component 3">
      <Real unit="m/s" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_a_W[1]" valueReference="26" causality="input" variability="continuous"
      description="external reference acceleration, world frame, component 1">
      <Real unit="m/s2" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="ext_a_W[2]" valueReference="27" causality="input" variability="continuous"
      description="external reference acceleration, world frame, component 2">
      <Real unit="m/s2" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="ext_a_W[3]" valueReference="28" causality="input" variability="continuous"
      description="external reference acceleration, world frame, component 3">
      <Real unit="m/s2" start="0.0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="ext_q_WB[1]" valueReference="29" causality="input" variability="continuous"
      description="external reference attitude quaternion (w, x, y, z), component 1">
      <Real unit="1" start="1.0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="ext_q_WB[2]" valueReference="30" causality="input" variability="continuous"
      description="external reference attitude quaternion (w, x, y, z), component 2">
      <Real unit="1" start="0.0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="ext_q_WB[3]" valueReference="31" causality="input" variability="continuous"
      description="external reference attitude quaternion (w, x, y, z), component 3">
      <Real unit="1" start="0.0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="ext_q_WB[4]" valueReference="32" causality="input" variability="continuous"
      description="external reference attitude quaternion (w, x, y, z), component 4">
      <Real unit="1" start="0.0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="ext_omega_B[1]" valueReference="33" causality="input" variability="continuous"
      description="external reference angular velocity, desired body frame, component 1">
      <Real unit="rad/s" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="ext_omega_B[2]" valueReference="34" causality="input" variability="continuous"
      description="external reference angular velocity, desired body frame, component 2">
      <Real unit="rad/s" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="ext_omega_B[3]" valueReference="35" causality="input" variability="continuous"
      description="external reference angular velocity, desired body frame, component 3">
      <Real unit="rad/s" start="0.0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="ext_alpha_B[1]" valueReference="36" causality="input" variability="continuous"
      description="external reference angular acceleration, desired body frame, component 1">
      <Real unit="rad/s2" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_alpha_B[2]" valueReference="37" causality="input" variability="continuous"
      description="external reference angular acceleration, desired body frame, component 2">
      <Real unit="rad/s2" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_alpha_B[3]" valueReference="38" causality="input" variability="continuous"
      description="external reference angular acceleration, desired body frame, component 3">
      <Real unit="rad/s2" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_contact_force_W[1]" valueReference="39" causality="input" variability="continuous"
      description="external desired contact force on the environment, world frame, component 1">
      <Real unit="N" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_contact_force_W[2]" valueReference="40" causality="input" variability="continuous"
      description="external desired contact force on the environment, world frame, component 2">
      <Real unit="N" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_contact_force_W[3]" valueReference="41" causality="input" variability="continuous"
      description="external desired contact force on the environment, world frame, component 3">
      <Real unit="N" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_contact_torque_B[1]" valueReference="42" causality="input" variability="continuous"
      description="external desired contact torque on the environment, body frame, component 1">
      <Real unit="N.m" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_contact_torque_B[2]" valueReference="43" causality="input" variability="continuous"
      description="external desired contact torque on the environment, body frame, component 2">
      <Real unit="N.m" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="ext_contact_torque_B[3]" valueReference="44" causality="input" variability="continuous"
      description="external desired contact torque on the environment, body frame, component 3">
      <Real unit="N.m" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="design_fingerprint" valueReference="183" causality="input" variability="discrete"
      description="the plant's design fingerprint (DronePlant design_fingerprint); 0, the start value, is not checked; any other value that differs from the fingerprint of this controller's design makes fmi2DoStep return fmi2Error">
      <Integer start="0" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[1]" valueReference="184" causality="input" variability="discrete"
      description="health of rotor 1 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 1">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[2]" valueReference="185" causality="input" variability="discrete"
      description="health of rotor 2 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 2">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[3]" valueReference="186" causality="input" variability="discrete"
      description="health of rotor 3 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 3">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[4]" valueReference="187" causality="input" variability="discrete"
      description="health of rotor 4 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 4">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[5]" valueReference="188" causality="input" variability="discrete"
      description="health of rotor 5 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 5">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[6]" valueReference="189" causality="input" variability="discrete"
      description="health of rotor 6 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 6">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[7]" valueReference="190" causality="input" variability="discrete"
      description="health of rotor 7 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 7">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[8]" valueReference="191" causality="input" variability="discrete"
      description="health of rotor 8 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 8">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[9]" valueReference="192" causality="input" variability="discrete"
      description="health of rotor 9 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 9">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[10]" valueReference="193" causality="input" variability="discrete"
      description="health of rotor 10 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 10">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[11]" valueReference="194" causality="input" variability="discrete"
      description="health of rotor 11 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 11">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_health[12]" valueReference="195" causality="input" variability="discrete"
      description="health of rotor 12 (1 healthy, 0 failed): it produces rotor_health times its commanded thrust; the allocation runs over the rotors with health above 0 (ignored beyond the rotor count), component 12">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="design" valueReference="45" causality="parameter" variability="fixed"
      description="design JSON path (absolute, or relative to resources/); empty = the packaged_design">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="packaged_design" valueReference="197" causality="parameter" variability="fixed"
      description="the packaged design loaded when the design parameter is empty">
      <Enumeration declaredType="aerowrench.PackagedDesign" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="controller" valueReference="46" causality="parameter" variability="fixed"
      description="wrench controller: pose (Tognon eq. 18) or hybrid (Park &amp; Kim eqs. 25-29)">
      <Enumeration declaredType="aerowrench.Controller" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="allocator" valueReference="47" causality="parameter" variability="fixed"
      description="allocator: pseudo_inverse, null_space_shift, bounded_min_norm or weighted_least_squares">
      <Enumeration declaredType="aerowrench.Allocator" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="reference" valueReference="48" causality="parameter" variability="fixed"
      description="built-in reference: hover, park_kim_contact or tognon_trajectory">
      <Enumeration declaredType="aerowrench.Reference" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kp_position[1]" valueReference="49" causality="parameter" variability="fixed"
      description="pose controller position P gain, component 1">
      <Real unit="N/m" start="40.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kp_position[2]" valueReference="50" causality="parameter" variability="fixed"
      description="pose controller position P gain, component 2">
      <Real unit="N/m" start="40.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kp_position[3]" valueReference="51" causality="parameter" variability="fixed"
      description="pose controller position P gain, component 3">
      <Real unit="N/m" start="40.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kd_position[1]" valueReference="52" causality="parameter" variability="fixed"
      description="pose controller position D gain, component 1">
      <Real unit="N.s/m" start="20.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kd_position[2]" valueReference="53" causality="parameter" variability="fixed"
      description="pose controller position D gain, component 2">
      <Real unit="N.s/m" start="20.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kd_position[3]" valueReference="54" causality="parameter" variability="fixed"
      description="pose controller position D gain, component 3">
      <Real unit="N.s/m" start="20.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ki_position[1]" valueReference="55" causality="parameter" variability="fixed"
      description="pose controller position I gain, component 1">
      <Real unit="N/(m.s)" start="10.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ki_position[2]" valueReference="56" causality="parameter" variability="fixed"
      description="pose controller position I gain, component 2">
      <Real unit="N/(m.s)" start="10.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ki_position[3]" valueReference="57" causality="parameter" variability="fixed"
      description="pose controller position I gain, component 3">
      <Real unit="N/(m.s)" start="10.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kp_attitude[1]" valueReference="58" causality="parameter" variability="fixed"
      description="pose controller attitude P gain, component 1">
      <Real unit="N.m/rad" start="4.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kp_attitude[2]" valueReference="59" causality="parameter" variability="fixed"
      description="pose controller attitude P gain, component 2">
      <Real unit="N.m/rad" start="4.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kp_attitude[3]" valueReference="60" causality="parameter" variability="fixed"
      description="pose controller attitude P gain, component 3">
      <Real unit="N.m/rad" start="4.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kd_attitude[1]" valueReference="61" causality="parameter" variability="fixed"
      description="pose controller attitude D gain, component 1">
      <Real unit="N.m.s/rad" start="1.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kd_attitude[2]" valueReference="62" causality="parameter" variability="fixed"
      description="pose controller attitude D gain, component 2">
      <Real unit="N.m.s/rad" start="1.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_kd_attitude[3]" valueReference="63" causality="parameter" variability="fixed"
      description="pose controller attitude D gain, component 3">
      <Real unit="N.m.s/rad" start="1.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ki_attitude[1]" valueReference="64" causality="parameter" variability="fixed"
      description="pose controller attitude I gain, component 1">
      <Real unit="N.m/(rad.s)" start="1.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ki_attitude[2]" valueReference="65" causality="parameter" variability="fixed"
      description="pose controller attitude I gain, component 2">
      <Real unit="N.m/(rad.s)" start="1.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ki_attitude[3]" valueReference="66" causality="parameter" variability="fixed"
      description="pose controller attitude I gain, component 3">
      <Real unit="N.m/(rad.s)" start="1.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_wrench[1]" valueReference="67" causality="parameter" variability="fixed"
      description="hybrid controller S_w diagonal (force rows world axes, torque rows body axes), component 1">
      <Real unit="1" start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_wrench[2]" valueReference="68" causality="parameter" variability="fixed"
      description="hybrid controller S_w diagonal (force rows world axes, torque rows body axes), component 2">
      <Real unit="1" start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_wrench[3]" valueReference="69" causality="parameter" variability="fixed"
      description="hybrid controller S_w diagonal (force rows world axes, torque rows body axes), component 3">
      <Real unit="1" start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_wrench[4]" valueReference="70" causality="parameter" variability="fixed"
      description="hybrid controller S_w diagonal (force rows world axes, torque rows body axes), component 4">
      <Real unit="1" start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_wrench[5]" valueReference="71" causality="parameter" variability="fixed"
      description="hybrid controller S_w diagonal (force rows world axes, torque rows body axes), component 5">
      <Real unit="1" start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_wrench[6]" valueReference="72" causality="parameter" variability="fixed"
      description="hybrid controller S_w diagonal (force rows world axes, torque rows body axes), component 6">
      <Real unit="1" start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_pose[1]" valueReference="73" causality="parameter" variability="fixed"
      description="hybrid controller S_p diagonal, component 1">
      <Real unit="1" start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_pose[2]" valueReference="74" causality="parameter" variability="fixed"
      description="hybrid controller S_p diagonal, component 2">
      <Real unit="1" start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_pose[3]" valueReference="75" causality="parameter" variability="fixed"
      description="hybrid controller S_p diagonal, component 3">
      <Real unit="1" start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_pose[4]" valueReference="76" causality="parameter" variability="fixed"
      description="hybrid controller S_p diagonal, component 4">
      <Real unit="1" start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_pose[5]" valueReference="77" causality="parameter" variability="fixed"
      description="hybrid controller S_p diagonal, component 5">
      <Real unit="1" start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_selection_pose[6]" valueReference="78" causality="parameter" variability="fixed"
      description="hybrid controller S_p diagonal, component 6">
      <Real unit="1" start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_force[1]" valueReference="79" causality="parameter" variability="fixed"
      description="hybrid controller force P gain, component 1">
      <Real unit="1" start="0.5" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_force[2]" valueReference="80" causality="parameter" variability="fixed"
      description="hybrid controller force P gain, component 2">
      <Real unit="1" start="0.5" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_force[3]" valueReference="81" causality="parameter" variability="fixed"
      description="hybrid controller force P gain, component 3">
      <Real unit="1" start="0.5" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_ki_force[1]" valueReference="82" causality="parameter" variability="fixed"
      description="hybrid controller force I gain, component 1">
      <Real unit="1/s" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_ki_force[2]" valueReference="83" causality="parameter" variability="fixed"
      description="hybrid controller force I gain, component 2">
      <Real unit="1/s" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_ki_force[3]" valueReference="84" causality="parameter" variability="fixed"
      description="hybrid controller force I gain, component 3">
      <Real unit="1/s" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_moment[1]" valueReference="85" causality="parameter" variability="fixed"
      description="hybrid controller moment P gain, component 1">
      <Real unit="1" start="0.5" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_moment[2]" valueReference="86" causality="parameter" variability="fixed"
      description="hybrid controller moment P gain, component 2">
      <Real unit="1" start="0.5" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_moment[3]" valueReference="87" causality="parameter" variability="fixed"
      description="hybrid controller moment P gain, component 3">
      <Real unit="1" start="0.5" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_ki_moment[1]" valueReference="88" causality="parameter" variability="fixed"
      description="hybrid controller moment I gain, component 1">
      <Real unit="1/s" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_ki_moment[2]" valueReference="89" causality="parameter" variability="fixed"
      description="hybrid controller moment I gain, component 2">
      <Real unit="1/s" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_ki_moment[3]" valueReference="90" causality="parameter" variability="fixed"
      description="hybrid controller moment I gain, component 3">
      <Real unit="1/s" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_position[1]" valueReference="91" causality="parameter" variability="fixed"
      description="hybrid controller position P gain, component 1">
      <Real unit="N/m" start="60.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_position[2]" valueReference="92" causality="parameter" variability="fixed"
      description="hybrid controller position P gain, component 2">
      <Real unit="N/m" start="60.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_position[3]" valueReference="93" causality="parameter" variability="fixed"
      description="hybrid controller position P gain, component 3">
      <Real unit="N/m" start="60.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kd_position[1]" valueReference="94" causality="parameter" variability="fixed"
      description="hybrid controller position D gain, component 1">
      <Real unit="N.s/m" start="30.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kd_position[2]" valueReference="95" causality="parameter" variability="fixed"
      description="hybrid controller position D gain, component 2">
      <Real unit="N.s/m" start="30.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kd_position[3]" valueReference="96" causality="parameter" variability="fixed"
      description="hybrid controller position D gain, component 3">
      <Real unit="N.s/m" start="30.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_attitude[1]" valueReference="97" causality="parameter" variability="fixed"
      description="hybrid controller attitude P gain, component 1">
      <Real unit="N.m/rad" start="8.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_attitude[2]" valueReference="98" causality="parameter" variability="fixed"
      description="hybrid controller attitude P gain, component 2">
      <Real unit="N.m/rad" start="8.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kp_attitude[3]" valueReference="99" causality="parameter" variability="fixed"
      description="hybrid controller attitude P gain, component 3">
      <Real unit="N.m/rad" start="8.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kd_attitude[1]" valueReference="100" causality="parameter" variability="fixed"
      description="hybrid controller attitude D gain, component 1">
      <Real unit="N.m.s/rad" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kd_attitude[2]" valueReference="101" causality="parameter" variability="fixed"
      description="hybrid controller attitude D gain, component 2">
      <Real unit="N.m.s/rad" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_kd_attitude[3]" valueReference="102" causality="parameter" variability="fixed"
      description="hybrid controller attitude D gain, component 3">
      <Real unit="N.m.s/rad" start="2.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_damping_wrench[1]" valueReference="103" causality="parameter" variability="fixed"
      description="hybrid controller velocity damping in force-controlled directions, component 1">
      <Real unit="N.s/m" start="20.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_damping_wrench[2]" valueReference="104" causality="parameter" variability="fixed"
      description="hybrid controller velocity damping in force-controlled directions, component 2">
      <Real unit="N.s/m" start="20.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="hybrid_damping_wrench[3]" valueReference="105" causality="parameter" variability="fixed"
      description="hybrid controller velocity damping in force-controlled directions, component 3">
      <Real unit="N.s/m" start="20.0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="tool_offset_B[1]" valueReference="106" causality="parameter" variability="fixed"
      description="tool tip from the centre of mass, body frame (r_com of Park &amp; Kim eq. 29), component 1; 0 when ft_torque_B is measured about the centre of mass, as DronePlant measures it">
      <Real unit="m" start="0.0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="tool_offset_B[2]" valueReference="107" causality="parameter" variability="fixed"
      description="tool tip from the centre of mass, body frame (r_com of Park &amp; Kim eq. 29), component 2; 0 when ft_torque_B is measured about the centre of mass, as DronePlant measures it">
      <Real unit="m" start="0.0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="tool_offset_B[3]" valueReference="108" causality="parameter" variability="fixed"
      description="tool tip from the centre of mass, body frame (r_com of Park &amp; Kim eq. 29), component 3; 0 when ft_torque_B is measured about the centre of mass, as DronePlant measures it">
      <Real unit="m" start="0.0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="hover_p_W[1]" valueReference="109" causality="parameter" variability="fixed"
      description="hover reference position, world frame, component 1">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="hover_p_W[2]" valueReference="110" causality="parameter" variability="fixed"
      description="hover reference position, world frame, component 2">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="hover_p_W[3]" valueReference="111" causality="parameter" variability="fixed"
      description="hover reference position, world frame, component 3">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="hover_q_WB[1]" valueReference="112" causality="parameter" variability="fixed"
      description="hover reference attitude quaternion (w, x, y, z), component 1">
      <Real unit="1" start="1.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="hover_q_WB[2]" valueReference="113" causality="parameter" variability="fixed"
      description="hover reference attitude quaternion (w, x, y, z), component 2">
      <Real unit="1" start="0.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="hover_q_WB[3]" valueReference="114" causality="parameter" variability="fixed"
      description="hover reference attitude quaternion (w, x, y, z), component 3">
      <Real unit="1" start="0.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="hover_q_WB[4]" valueReference="115" causality="parameter" variability="fixed"
      description="hover reference attitude quaternion (w, x, y, z), component 4">
      <Real unit="1" start="0.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="contact_ramp_start" valueReference="116" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: start of the quintic wrench ramp">
      <Real unit="s" start="5.0" min="-1e30" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="contact_ramp_end" valueReference="117" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: end of the quintic wrench ramp">
      <Real unit="s" start="15.0" min="-1e30" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="contact_final_force_W[1]" valueReference="118" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: final contact force on the environment, world frame, component 1">
      <Real unit="N" start="45.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_final_force_W[2]" valueReference="119" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: final contact force on the environment, world frame, component 2">
      <Real unit="N" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_final_force_W[3]" valueReference="120" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: final contact force on the environment, world frame, component 3">
      <Real unit="N" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_final_torque_B[1]" valueReference="121" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: final contact torque, body frame, component 1">
      <Real unit="N.m" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_final_torque_B[2]" valueReference="122" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: final contact torque, body frame, component 2">
      <Real unit="N.m" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_final_torque_B[3]" valueReference="123" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: final contact torque, body frame, component 3">
      <Real unit="N.m" start="0.0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_p_W[1]" valueReference="124" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: held position, world frame, component 1">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="contact_p_W[2]" valueReference="125" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: held position, world frame, component 2">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="contact_p_W[3]" valueReference="126" causality="parameter" variability="fixed"
      description="Park &amp; Kim contact profile: held position, world frame, component 3">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_duration" valueReference="127" causality="parameter" variability="fixed"
      description="Tognon trajectory duration">
      <Real unit="s" start="40.0" min="0" max="1e30"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_p_start_W[1]" valueReference="128" causality="parameter" variability="fixed"
      description="Tognon trajectory start position, world frame, component 1">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_p_start_W[2]" valueReference="129" causality="parameter" variability="fixed"
      description="Tognon trajectory start position, world frame, component 2">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_p_start_W[3]" valueReference="130" causality="parameter" variability="fixed"
      description="Tognon trajectory start position, world frame, component 3">
      <Real unit="m" start="0.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_p_final_W[1]" valueReference="131" causality="parameter" variability="fixed"
      description="Tognon trajectory final position, world frame, component 1">
      <Real unit="m" start="2.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_p_final_W[2]" valueReference="132" causality="parameter" variability="fixed"
      description="Tognon trajectory final position, world frame, component 2">
      <Real unit="m" start="1.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_p_final_W[3]" valueReference="133" causality="parameter" variability="fixed"
      description="Tognon trajectory final position, world frame, component 3">
      <Real unit="m" start="1.0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_azimuth_turns" valueReference="134" causality="parameter" variability="fixed"
      description="Tognon trajectory: revolutions of the body z axis about z_W">
      <Real unit="1" start="4.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_polar_cycles" valueReference="135" causality="parameter" variability="fixed"
      description="Tognon trajectory: polar sweeps of the body z axis">
      <Real unit="1" start="2.0" min="-1e3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="tognon_polar_amplitude" valueReference="136" causality="parameter" variability="fixed"
      description="Tognon trajectory: polar amplitude of the body z axis">
      <Real unit="rad" start="2.356194490192345" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_count" valueReference="137" causality="calculatedParameter" variability="fixed"
      description="number of rotors of the design (live thrust channels)">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[1]" valueReference="138" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 1">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[2]" valueReference="139" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 2">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[3]" valueReference="140" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 3">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[4]" valueReference="141" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 4">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[5]" valueReference="142" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 5">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[6]" valueReference="143" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 6">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[7]" valueReference="144" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 7">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[8]" valueReference="145" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 8">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[9]" valueReference="146" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 9">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[10]" valueReference="147" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 10">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[11]" valueReference="148" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 11">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_cmd[12]" valueReference="149" causality="output" variability="discrete"
      description="rotor thrust command (0 beyond the rotor count), component 12">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_cmd[1]" valueReference="150" causality="output" variability="discrete"
      description="wrench the controller asked for [f_B; tau_B], body frame, component 1">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_cmd[2]" valueReference="151" causality="output" variability="discrete"
      description="wrench the controller asked for [f_B; tau_B], body frame, component 2">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_cmd[3]" valueReference="152" causality="output" variability="discrete"
      description="wrench the controller asked for [f_B; tau_B], body frame, component 3">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_cmd[4]" valueReference="153" causality="output" variability="discrete"
      description="wrench the controller asked for [f_B; tau_B], body frame, component 4">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_cmd[5]" valueReference="154" causality="output" variability="discrete"
      description="wrench the controller asked for [f_B; tau_B], body frame, component 5">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_cmd[6]" valueReference="155" causality="output" variability="discrete"
      description="wrench the controller asked for [f_B; tau_B], body frame, component 6">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_alloc[1]" valueReference="156" causality="output" variability="discrete"
      description="wrench the allocated thrusts produce, F u = [f_B; tau_B], body frame, component 1">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_alloc[2]" valueReference="157" causality="output" variability="discrete"
      description="wrench the allocated thrusts produce, F u = [f_B; tau_B], body frame, component 2">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_alloc[3]" valueReference="158" causality="output" variability="discrete"
      description="wrench the allocated thrusts produce, F u = [f_B; tau_B], body frame, component 3">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_alloc[4]" valueReference="159" causality="output" variability="discrete"
      description="wrench the allocated thrusts produce, F u = [f_B; tau_B], body frame, component 4">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_alloc[5]" valueReference="160" causality="output" variability="discrete"
      description="wrench the allocated thrusts produce, F u = [f_B; tau_B], body frame, component 5">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_alloc[6]" valueReference="161" causality="output" variability="discrete"
      description="wrench the allocated thrusts produce, F u = [f_B; tau_B], body frame, component 6">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="162" causality="output" variability="discrete"
      description="the allocator could not produce wrench_cmd exactly">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="actuation_state" valueReference="196" causality="output" variability="discrete"
      description="what the healthy rotors (rotor_health above 0) can actuate: 0 full (rank 6 and a strictly positive null vector); 1 not fully actuated: wrench_cmd is produced exactly when the healthy rotors can reach it (saturated false), else force and roll/pitch torque are kept and yaw torque is given up; 2 no healthy rotor (every command at its thrust minimum)">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="ref_p_W[1]" valueReference="163" causality="output" variability="discrete"
      description="reference position in use, world frame, component 1">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ref_p_W[2]" valueReference="164" causality="output" variability="discrete"
      description="reference position in use, world frame, component 2">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ref_p_W[3]" valueReference="165" causality="output" variability="discrete"
      description="reference position in use, world frame, component 3">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ref_v_W[1]" valueReference="166" causality="output" variability="discrete"
      description="reference velocity in use, world frame, component 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_v_W[2]" valueReference="167" causality="output" variability="discrete"
      description="reference velocity in use, world frame, component 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_v_W[3]" valueReference="168" causality="output" variability="discrete"
      description="reference velocity in use, world frame, component 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_q_WB[1]" valueReference="169" causality="output" variability="discrete"
      description="reference attitude in use (w, x, y, z), component 1">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ref_q_WB[2]" valueReference="170" causality="output" variability="discrete"
      description="reference attitude in use (w, x, y, z), component 2">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ref_q_WB[3]" valueReference="171" causality="output" variability="discrete"
      description="reference attitude in use (w, x, y, z), component 3">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ref_q_WB[4]" valueReference="172" causality="output" variability="discrete"
      description="reference attitude in use (w, x, y, z), component 4">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega_B[1]" valueReference="173" causality="output" variability="discrete"
      description="reference angular velocity in use, desired body frame, component 1">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega_B[2]" valueReference="174" causality="output" variability="discrete"
      description="reference angular velocity in use, desired body frame, component 2">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_omega_B[3]" valueReference="175" causality="output" variability="discrete"
      description="reference angular velocity in use, desired body frame, component 3">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref_contact_force_W[1]" valueReference="176" causality="output" variability="discrete"
      description="desired contact force in use, world frame, component 1">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ref_contact_force_W[2]" valueReference="177" causality="output" variability="discrete"
      description="desired contact force in use, world frame, component 2">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ref_contact_force_W[3]" valueReference="178" causality="output" variability="discrete"
      description="desired contact force in use, world frame, component 3">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ref_contact_torque_B[1]" valueReference="179" causality="output" variability="discrete"
      description="desired contact torque in use, body frame, component 1">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="ref_contact_torque_B[2]" valueReference="180" causality="output" variability="discrete"
      description="desired contact torque in use, body frame, component 2">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="ref_contact_torque_B[3]" valueReference="181" causality="output" variability="discrete"
      description="desired contact torque in use, body frame, component 3">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="time" valueReference="182" causality="independent" variability="continuous"
      description="simulation time">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
