<?xml version="1.0" encoding="UTF-8"?>
<Application_inputs>
    <Project name="15 DOF humanoid"/>
    <Show_rendering value="false"/>
    <Structure_debug value="false"/>
    <Load_environment value="false"/>
    <Save_environment_at_last_frame value="true"/>
    <Camera_settings>
        <Position x="15.0" y="8.0" z="25.0"/>
        <Orientation roll="0.0" pitch="0.0" yaw="45.0"/>
    </Camera_settings>
    <Structure_settings>
        <Position x="0.0" y="0.0" z="0.0"/>
    </Structure_settings>
    <Scene_environment model_name=""/>
    <GA_settings genotype_dimension="0" number_of_individuals="150" number_of_generations="150" selection_rate="0.1" discard_rate="0.1" mutation_probability="0.3" min_mutation_probability="0.0" max_mutation_probability="0.4" mutation_probability_normalizer="4.0" use_dynamic_mutation_probability="true" a_good_solution_value="0.01" load_generation="false"/>
    <Editor_view>
        <Orbit_target x="0.0" y="4.13" z="5.0"/>
        <Orbit distance="22.0" yaw="45.0" pitch="15.0"/>
    </Editor_view>
</Application_inputs>
