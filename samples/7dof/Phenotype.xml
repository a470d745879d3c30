<?xml version="1.0" encoding="UTF-8"?>
<Phenotype>
    <Valuation_parameters>
        <Time_steps number="1">
            <Step value="5.0"/>
        </Time_steps>
        <Standardizing_values distance="10.0" velocity="10.0" energy="1e+05"/>
        <Joints_controlled number="7">
            <Joint name="abdomen_pitch"/>
            <Joint name="left_hip_pitch"/>
            <Joint name="left_knee_pitch"/>
            <Joint name="left_ankle_pitch"/>
            <Joint name="right_hip_pitch"/>
            <Joint name="right_knee_pitch"/>
            <Joint name="right_ankle_pitch"/>
        </Joints_controlled>
    </Valuation_parameters>
    <COM_controlled_in_position is_Controlled="false"/>
    <Bodies_controlled_in_position number="1">
        <Body>
            <Name value="pelvis"/>
            <Goal is_the_desired_position="false" x="0.0" y="0.0" z="10.0" use_x="true" use_y="true" use_z="true"/>
            <Max_distance_accepted x="0.0" y="2.0" z="0.0"/>
            <Advanced_thresholds_control control_x_only_at_end="false" control_y_only_at_end="false" control_z_only_at_end="false" accurate_x_control="true" accurate_y_control="true" accurate_z_control="true"/>
        </Body>
    </Bodies_controlled_in_position>
    <COM_controlled_in_velocity is_Controlled="false"/>
    <Bodies_controlled_in_velocity number="0"/>
    <Energy_minimized is_Controlled="false"/>
    <Foot_bodies number="2">
        <Body name="left_foot"/>
        <Body name="right_foot"/>
    </Foot_bodies>
    <Penalties mode="additive" check_interval="0.1" per_violation="0.02"/>
    <Controller kind="gait" tracking_gain="10.0" ramp_seconds="0.5">
        <Mirrored left="left_hip_pitch" right="right_hip_pitch"/>
        <Mirrored left="left_knee_pitch" right="right_knee_pitch"/>
        <Mirrored left="left_ankle_pitch" right="right_ankle_pitch"/>
        <Balance body="torso" signals="pitch pitch_rate speed_error" max_gain="1.0" forward_speed="2.0"/>
    </Controller>
    <Fall_check only_feet_touch_ground="true" end_when_fallen="true" penalty_per_violation="0.02">
        <Upright body="torso" max_tilt_deg="30.0" min_height="0.0"/>
    </Fall_check>
</Phenotype>
