<?xml version="1.0" encoding="UTF-8"?>
<Phenotype>
    <Valuation_parameters>
        <Time_steps number="1">
            <Step value="5.0"/>
        </Time_steps>
        <Standardizing_values distance="10.0" velocity="10.0" energy="1e+05"/>
        <Joints_controlled number="8">
            <Joint name="Leg_1_hip_pitch"/>
            <Joint name="Leg_1_knee_pitch"/>
            <Joint name="Leg_2_hip_pitch"/>
            <Joint name="Leg_2_knee_pitch"/>
            <Joint name="Leg_3_hip_pitch"/>
            <Joint name="Leg_3_knee_pitch"/>
            <Joint name="Leg_4_hip_pitch"/>
            <Joint name="Leg_4_knee_pitch"/>
        </Joints_controlled>
    </Valuation_parameters>
    <COM_controlled_in_position is_Controlled="false"/>
    <Bodies_controlled_in_position number="1">
        <Body>
            <Name value="torso"/>
            <Goal is_the_desired_position="false" x="0.0" y="0.0" z="10.0" use_x="true" use_y="true" use_z="true"/>
            <Max_distance_accepted x="0.0" y="2.0" z="0.0"/>
            <Advanced_thresholds_control control_x_only_at_end="false" control_y_only_at_end="false" control_z_only_at_end="false" accurate_x_control="true" accurate_y_control="true" accurate_z_control="true"/>
        </Body>
    </Bodies_controlled_in_position>
    <COM_controlled_in_velocity is_Controlled="false"/>
    <Bodies_controlled_in_velocity number="0"/>
    <Energy_minimized is_Controlled="false"/>
    <Foot_bodies number="4">
        <Body name="Leg_1_inf"/>
        <Body name="Leg_2_inf"/>
        <Body name="Leg_3_inf"/>
        <Body name="Leg_4_inf"/>
    </Foot_bodies>
    <Controller kind="gait" tracking_gain="10.0" ramp_seconds="0.5">
        <Mirrored left="Leg_2_hip_pitch" right="Leg_1_hip_pitch"/>
        <Mirrored left="Leg_2_knee_pitch" right="Leg_1_knee_pitch"/>
        <Mirrored left="Leg_4_hip_pitch" right="Leg_3_hip_pitch"/>
        <Mirrored left="Leg_4_knee_pitch" right="Leg_3_knee_pitch"/>
        <Balance body="torso" signals="pitch pitch_rate speed_error" max_gain="1.0" forward_speed="2.0" by_leg="true"/>
    </Controller>
    <Fall_check only_feet_touch_ground="true" end_when_fallen="true">
        <Upright body="torso" max_tilt_deg="30.0" min_height="0.0"/>
    </Fall_check>
</Phenotype>
