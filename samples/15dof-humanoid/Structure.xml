<?xml version="1.0" encoding="UTF-8"?>
<Structure>
    <Bodies number_of_bodies="17">
        <Body>
            <Name value="pelvis"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.0" y="4.91" z="0.0"/>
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
            <Position x="0.0" y="6.51" z="0.0"/>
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
            <Position x="0.45" y="3.41" z="0.0"/>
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
            <Position x="0.45" y="1.41" z="0.0"/>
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
            <Name value="left_hip_link"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.45" y="4.46" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.5"/>
            <Dimension x="0.3" y="0.05" z="0.3"/>
            <Colour r="0.5" g="0.5" b="0.5"/>
        </Body>
        <Body>
            <Name value="left_ankle_link"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.45" y="0.36" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.3"/>
            <Dimension x="0.25" y="0.05" z="0.25"/>
            <Colour r="0.5" g="0.5" b="0.5"/>
        </Body>
        <Body>
            <Name value="right_thigh"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-0.45" y="3.41" z="0.0"/>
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
            <Position x="-0.45" y="1.41" z="0.0"/>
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
        <Body>
            <Name value="right_hip_link"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-0.45" y="4.46" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.5"/>
            <Dimension x="0.3" y="0.05" z="0.3"/>
            <Colour r="0.5" g="0.5" b="0.5"/>
        </Body>
        <Body>
            <Name value="right_ankle_link"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-0.45" y="0.36" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.3"/>
            <Dimension x="0.25" y="0.05" z="0.25"/>
            <Colour r="0.5" g="0.5" b="0.5"/>
        </Body>
        <Body>
            <Name value="head"/>
            <Material name="sphere"/>
            <Type value="sphere"/>
            <Position x="0.0" y="8.27" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="3.0"/>
            <Dimension radius="0.55"/>
            <Colour r="0.9" g="0.74" b="0.6"/>
        </Body>
        <Body>
            <Name value="left_upper_arm"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="1.07" y="6.7" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="1.5"/>
            <Dimension x="0.22" y="0.8" z="0.22"/>
            <Colour r="0.25" g="0.45" b="0.8"/>
        </Body>
        <Body>
            <Name value="left_forearm"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="1.07" y="4.9" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="1.2"/>
            <Dimension x="0.18" y="1.0" z="0.18"/>
            <Colour r="0.9" g="0.74" b="0.6"/>
        </Body>
        <Body>
            <Name value="right_upper_arm"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-1.07" y="6.7" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="1.5"/>
            <Dimension x="0.22" y="0.8" z="0.22"/>
            <Colour r="0.25" g="0.45" b="0.8"/>
        </Body>
        <Body>
            <Name value="right_forearm"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="-1.07" y="4.9" z="0.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="1.2"/>
            <Dimension x="0.18" y="1.0" z="0.18"/>
            <Colour r="0.9" g="0.74" b="0.6"/>
        </Body>
    </Bodies>
    <Revolute_Joints number_of_revolute_joints="15">
        <Joint>
            <Name value="abdomen_pitch"/>
            <Actors actor0="pelvis" actor1="torso"/>
            <Anchor x="0.0" y="5.31" z="0.0"/>
            <Axis x="1.0" y="0.0" z="0.0"/>
            <Limits low="-20.0" high="45.0"/>
            <Max_force value="300.0"/>
        </Joint>
        <Joint>
            <Name value="left_hip_roll"/>
            <Actors actor0="pelvis" actor1="left_hip_link"/>
            <Anchor x="0.45" y="4.51" z="0.0"/>
            <Axis x="0.0" y="0.0" z="1.0"/>
            <Limits low="-10.0" high="30.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="left_hip_pitch"/>
            <Actors actor0="left_hip_link" actor1="left_thigh"/>
            <Anchor x="0.45" y="4.41" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-30.0" high="90.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="left_knee_pitch"/>
            <Actors actor0="left_thigh" actor1="left_shank"/>
            <Anchor x="0.45" y="2.41" z="0.0"/>
            <Axis x="1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="120.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="left_ankle_pitch"/>
            <Actors actor0="left_shank" actor1="left_ankle_link"/>
            <Anchor x="0.45" y="0.41" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-45.0" high="20.0"/>
            <Max_force value="300.0"/>
        </Joint>
        <Joint>
            <Name value="left_ankle_roll"/>
            <Actors actor0="left_ankle_link" actor1="left_foot"/>
            <Anchor x="0.45" y="0.31" z="0.0"/>
            <Axis x="0.0" y="0.0" z="1.0"/>
            <Limits low="-20.0" high="20.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="right_hip_roll"/>
            <Actors actor0="pelvis" actor1="right_hip_link"/>
            <Anchor x="-0.45" y="4.51" z="0.0"/>
            <Axis x="0.0" y="0.0" z="-1.0"/>
            <Limits low="-10.0" high="30.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="right_hip_pitch"/>
            <Actors actor0="right_hip_link" actor1="right_thigh"/>
            <Anchor x="-0.45" y="4.41" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-30.0" high="90.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="right_knee_pitch"/>
            <Actors actor0="right_thigh" actor1="right_shank"/>
            <Anchor x="-0.45" y="2.41" z="0.0"/>
            <Axis x="1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="120.0"/>
            <Max_force value="400.0"/>
        </Joint>
        <Joint>
            <Name value="right_ankle_pitch"/>
            <Actors actor0="right_shank" actor1="right_ankle_link"/>
            <Anchor x="-0.45" y="0.41" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-45.0" high="20.0"/>
            <Max_force value="300.0"/>
        </Joint>
        <Joint>
            <Name value="right_ankle_roll"/>
            <Actors actor0="right_ankle_link" actor1="right_foot"/>
            <Anchor x="-0.45" y="0.31" z="0.0"/>
            <Axis x="0.0" y="0.0" z="-1.0"/>
            <Limits low="-20.0" high="20.0"/>
            <Max_force value="200.0"/>
        </Joint>
        <Joint>
            <Name value="left_shoulder_pitch"/>
            <Actors actor0="torso" actor1="left_upper_arm"/>
            <Anchor x="0.85" y="7.3" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-50.0" high="150.0"/>
            <Max_force value="40.0"/>
        </Joint>
        <Joint>
            <Name value="left_elbow_pitch"/>
            <Actors actor0="left_upper_arm" actor1="left_forearm"/>
            <Anchor x="1.07" y="5.9" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="140.0"/>
            <Max_force value="20.0"/>
        </Joint>
        <Joint>
            <Name value="right_shoulder_pitch"/>
            <Actors actor0="torso" actor1="right_upper_arm"/>
            <Anchor x="-0.85" y="7.3" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="-50.0" high="150.0"/>
            <Max_force value="40.0"/>
        </Joint>
        <Joint>
            <Name value="right_elbow_pitch"/>
            <Actors actor0="right_upper_arm" actor1="right_forearm"/>
            <Anchor x="-1.07" y="5.9" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="140.0"/>
            <Max_force value="20.0"/>
        </Joint>
    </Revolute_Joints>
    <Fixed_Joints number_of_fixed_joints="1">
        <Joint>
            <Name value="head_weld"/>
            <Actors actor0="torso" actor1="head"/>
        </Joint>
    </Fixed_Joints>
</Structure>
