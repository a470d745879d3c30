<?xml version="1.0" ?>
<Structure>

<Bodies number_of_bodies = "3" >

<Body>
<Name value = "Leg_1_sphere" />
<Material name = "sphere" />
<Type value = "sphere" />
<Position x = "-1.4" y = "4.4" z = "1.6" />
<Orientation angle = "0.0" x = "0.0" y = "1.0" z = "0.0" />
<COM_local_position x = "0.0" y = "0.0" z = "0.0" />
<Mass value = "0.5" />
<Dimension radius = "0.4" />

</Body>

<Body>
<Name value = "Leg_1_sup" />
 <Material name = "cube" />
<Type value = "box" />
<Position x = "-1.4" y = "3.0" z = "1.6" />
<Orientation angle = "0.0" x = "0.0" y = "1.0" z = "0.0" />
<COM_local_position x = "0.0" y = "0.0" z = "0.0" />
<Mass value = "3.0" />
<Dimension x = "0.4" y = "1.0" z = "0.4" />

</Body>

<Body>
<Name value = "Leg_1_inf" />
<Material name = "cube" />
<Type value = "box" />
<Position x = "-1.4" y = "1.0" z = "1.6" />
<Orientation angle = "0.0" x = "0.0" y = "1.0" z = "0.0" />
<COM_local_position x = "0.0" y = "0.0" z = "0.0" />
<Mass value = "3.0" />
<Dimension x = "0.39" y = "1.0" z = "0.4" />

</Body>

</Bodies>

<Revolute_Joints number_of_revolute_joints = "1" >

<Joint>
<Name value = "Leg_1_pitch" />
<Actors actor0 = "Leg_1_sup" actor1 = "Leg_1_inf" />
<Anchor x = "-1.4" y = "2.0" z = "2.0" />
<Axis x = "-1.0" y = "0.0" z = "0.0" />
<Limits low = "5.0" high = "60.0" />
<Max_force value = "100.0" />

</Joint>

</Revolute_Joints>

<Fixed_Joints number_of_fixed_joints = "1" >

<Joint>
<Actors actor0 = "Leg_1_sup" actor1 = "Leg_1_sphere" />

</Joint>

</Fixed_Joints>

</Structure>
