<?xml version="1.0" encoding="UTF-8"?>
<Structure>
    <Bodies number_of_bodies="2">
        <Body>
            <Name value="rear_block"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.0" y="0.41" z="-1.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="1.0"/>
            <Dimension x="0.8" y="0.4" z="1.0"/>
            <Colour r="0.85" g="0.5" b="0.2"/>
        </Body>
        <Body>
            <Name value="front_block"/>
            <Material name="cube"/>
            <Type value="box"/>
            <Position x="0.0" y="0.41" z="1.0"/>
            <Orientation angle="0.0" x="0.0" y="1.0" z="0.0"/>
            <COM_local_position x="0.0" y="0.0" z="0.0"/>
            <Mass value="0.5"/>
            <Dimension x="0.8" y="0.4" z="1.0"/>
            <Colour r="0.92" g="0.78" b="0.3"/>
        </Body>
    </Bodies>
    <Revolute_Joints number_of_revolute_joints="1">
        <Joint>
            <Name value="middle_pitch"/>
            <Actors actor0="rear_block" actor1="front_block"/>
            <Anchor x="0.0" y="0.81" z="0.0"/>
            <Axis x="-1.0" y="0.0" z="0.0"/>
            <Limits low="0.0" high="90.0"/>
            <Max_force value="100.0"/>
        </Joint>
    </Revolute_Joints>
    <Fixed_Joints number_of_fixed_joints="0"/>
</Structure>
