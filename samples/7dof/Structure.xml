<?xml version="1.0" encoding="UTF-8"?>
<Structure>
    <Bodies number_of_bodies="8">
        <Body>
            <Name value="pelvis"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.0" y="4.71" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="6.0"/>
            <Dimension x="0.85" y="0.4" z="0.5"/>
            <Colour r="0.22" g="0.27" b="0.42"/>
        </Body>
        <Body>
            <Name value="torso"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.0" y="6.31" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="12.0"/>
            <Dimension x="0.85" y="1.2" z="0.5"/>
            <Colour r="0.25" g="0.45" b="0.8"/>
        </Body>
        <Body>
            <Name value="left_thigh"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.45" y="3.31" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.2" z="0.0"/>
            <Mass value="4.0"/>
            <Dimension x="0.38" y="1.0" z="0.38"/>
            <Colour r="0.3" g="0.35" b="0.55"/>
        </Body>
        <Body>
            <Name value="left_shank"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.45" y="1.31" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.15" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.35" y="1.0" z="0.35"/>
            <Colour r="0.3" g="0.35" b="0.55"/>
        </Body>
        <Body>
            <Name value="left_foot"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.45" y="0.16" z="0.3"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="2.0"/>
            <Dimension x="0.35" y="0.15" z="0.7"/>
            <Colour r="0.35" g="0.22" b="0.12"/>
        </Body>
        <Body>
            <Name value="right_thigh"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-0.45" y="3.31" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.2" z="0.0"/>
            <Mass value="4.0"/>
            <Dimension x="0.38" y="1.0" z="0.38"/>
            <Colour r="0.3" g="0.35" b="0.55"/>
        </Body>
        <Body>
            <Name value="right_shank"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-0.45" y="1.31" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.15" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension x="0.35" y="1.0" z="0.35"/>
            <Colour r="0.3" g="0.35" b="0.55"/>
        </Body>
        <Body>
            <Name value="right_foot"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-0.45" y="0.16" z="0.3"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="2.0"/>
            <Dimension x="0.35" y="0.15" z="0.7"/>
            <Colour r="0.35" g="0.22" b="0.12"/>
        </Body>
    </Bodies>
    <Revolute_Joints number_of_revolute_joints="7">
        <Joint>
            <Name value="abdomen_pitch"/>
            <Actors actor0="pelvis" actor1="torso"/>
            <Anchor x="0.0" y="5.11" z="0.0"/>
            <Axis x="1.0" y="0.0" z="0.0"/>
            <Limits low="-20.0" high="45.0"/>
            <Max_force value="300.0"/>
        </Joint>
        <Joint>
            <Name value="left_hip_pitch"/>
            <Actors actor0="pelvis" actor1="left_thigh"/>
            <Anchor x="0.45" y="4.31" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-30.0" high="90.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="left_knee_pitch"/>
            <Actors actor0="left_thigh" actor1="left_shank"/>
            <Anchor x="0.45" y="2.31" z="0.0"/>
            <Axis x="1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="120.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="left_ankle_pitch"/>
            <Actors actor0="left_shank" actor1="left_foot"/>
            <Anchor x="0.45" y="0.31" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-45.0" high="20.0"/>
            <Max_force value="300.0"/>
        </Joint>
        <Joint>
            <Name value="right_hip_pitch"/>
            <Actors actor0="pelvis" actor1="right_thigh"/>
            <Anchor x="-0.45" y="4.31" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-30.0" high="90.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="right_knee_pitch"/>
            <Actors actor0="right_thigh" actor1="right_shank"/>
            <Anchor x="-0.45" y="2.31" z="0.0"/>
            <Axis x="1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="120.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="right_ankle_pitch"/>
            <Actors actor0="right_shank" actor1="right_foot"/>
            <Anchor x="-0.45" y="0.31" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-45.0" high="20.0"/>
            <Max_force value="300.0"/>
        </Joint>
    </Revolute_Joints>
    <Fixed_Joints number_of_fixed_joints="0"/>
</Structure>
