baseplan_add_test(test_scenario_loader SOURCES test_scenario_loader.cpp LIBS baseplan::core)
baseplan_add_test(test_collision_scene SOURCES test_collision_scene.cpp LIBS baseplan::core)
