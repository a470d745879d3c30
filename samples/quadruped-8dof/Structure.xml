<?xml version="1.0" encoding="UTF-8"?>
<Structure>
    <Bodies number_of_bodies="13">
        <Body>
            <Name value="torso"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.0" y="4.41" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="10.0"/>
            <Dimension x="1.0" y="0.4" z="2.2"/>
            <Colour r="0.25" g="0.45" b="0.8"/>
        </Body>
        <Body>
            <Name value="Leg_1_sphere"/>
            <Material name="sphere"/>
            <Type value="sphere"/>
            <Position x="-1.42" y="4.41" z="1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.5"/>
            <Dimension radius="0.4"/>
            <Colour r="0.4" g="0.25" b="0.15"/>
        </Body>
        <Body>
            <Name value="Leg_1_sup"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-1.42" y="3.01" z="1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.4" y="1.0" z="0.4"/>
            <Colour r="0.62" g="0.42" b="0.27"/>
        </Body>
        <Body>
            <Name value="Leg_1_inf"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-1.42" y="1.01" z="1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.39" y="1.0" z="0.4"/>
            <Colour r="0.7" g="0.5" b="0.33"/>
        </Body>
        <Body>
            <Name value="Leg_2_sphere"/>
            <Material name="sphere"/>
            <Type value="sphere"/>
            <Position x="1.42" y="4.41" z="1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.5"/>
            <Dimension radius="0.4"/>
            <Colour r="0.4" g="0.25" b="0.15"/>
        </Body>
        <Body>
            <Name value="Leg_2_sup"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="1.42" y="3.01" z="1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.4" y="1.0" z="0.4"/>
            <Colour r="0.62" g="0.42" b="0.27"/>
        </Body>
        <Body>
            <Name value="Leg_2_inf"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="1.42" y="1.01" z="1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.39" y="1.0" z="0.4"/>
            <Colour r="0.7" g="0.5" b="0.33"/>
        </Body>
        <Body>
            <Name value="Leg_3_sphere"/>
            <Material name="sphere"/>
            <Type value="sphere"/>
            <Position x="-1.42" y="4.41" z="-1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.5"/>
            <Dimension radius="0.4"/>
            <Colour r="0.4" g="0.25" b="0.15"/>
        </Body>
        <Body>
            <Name value="Leg_3_sup"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-1.42" y="3.01" z="-1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.4" y="1.0" z="0.4"/>
            <Colour r="0.62" g="0.42" b="0.27"/>
        </Body>
        <Body>
            <Name value="Leg_3_inf"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-1.42" y="1.01" z="-1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.39" y="1.0" z="0.4"/>
            <Colour r="0.7" g="0.5" b="0.33"/>
        </Body>
        <Body>
            <Name value="Leg_4_sphere"/>
            <Material name="sphere"/>
            <Type value="sphere"/>
            <Position x="1.42" y="4.41" z="-1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.5"/>
            <Dimension radius="0.4"/>
            <Colour r="0.4" g="0.25" b="0.15"/>
        </Body>
        <Body>
            <Name value="Leg_4_sup"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="1.42" y="3.01" z="-1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.4" y="1.0" z="0.4"/>
            <Colour r="0.62" g="0.42" b="0.27"/>
        </Body>
        <Body>
            <Name value="Leg_4_inf"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="1.42" y="1.01" z="-1.6"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.39" y="1.0" z="0.4"/>
            <Colour r="0.7" g="0.5" b="0.33"/>
        </Body>
    </Bodies>
    <Revolute_Joints number_of_revolute_joints="8">
        <Joint>
            <Name value="Leg_1_hip_pitch"/>
            <Actors actor0="torso" actor1="Leg_1_sphere"/>
            <Anchor x="-1.42" y="4.41" z="1.6"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-45.0" high="45.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="Leg_1_knee_pitch"/>
            <Actors actor0="Leg_1_sup" actor1="Leg_1_inf"/>
            <Anchor x="-1.42" y="2.01" z="2.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="60.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="Leg_2_hip_pitch"/>
            <Actors actor0="torso" actor1="Leg_2_sphere"/>
            <Anchor x="1.42" y="4.41" z="1.6"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-45.0" high="45.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="Leg_2_knee_pitch"/>
            <Actors actor0="Leg_2_sup" actor1="Leg_2_inf"/>
            <Anchor x="1.42" y="2.01" z="2.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="60.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="Leg_3_hip_pitch"/>
            <Actors actor0="torso" actor1="Leg_3_sphere"/>
            <Anchor x="-1.42" y="4.41" z="-1.6"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-45.0" high="45.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="Leg_3_knee_pitch"/>
            <Actors actor0="Leg_3_sup" actor1="Leg_3_inf"/>
            <Anchor x="-1.42" y="2.01" z="-1.2"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="60.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="Leg_4_hip_pitch"/>
            <Actors actor0="torso" actor1="Leg_4_sphere"/>
            <Anchor x="1.42" y="4.41" z="-1.6"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-45.0" high="45.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="Leg_4_knee_pitch"/>
            <Actors actor0="Leg_4_sup" actor1="Leg_4_inf"/>
            <Anchor x="1.42" y="2.01" z="-1.2"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="60.0"/>
            <Max_force value="200.0"/>
        </Joint>
    </Revolute_Joints>
    <Fixed_Joints number_of_fixed_joints="4">
        <Joint>
            <Name value="Leg_1_sphere_weld"/>
            <Actors actor0="Leg_1_sup" actor1="Leg_1_sphere"/>
        </Joint>
        <Joint>
            <Name value="Leg_2_sphere_weld"/>
            <Actors actor0="Leg_2_sup" actor1="Leg_2_sphere"/>
        </Joint>
        <Joint>
            <Name value="Leg_3_sphere_weld"/>
            <Actors actor0="Leg_3_sup" actor1="Leg_3_sphere"/>
        </Joint>
        <Joint>
            <Name value="Leg_4_sphere_weld"/>
            <Actors actor0="Leg_4_sup" actor1="Leg_4_sphere"/>
        </Joint>
    </Fixed_Joints>
</Structure>
