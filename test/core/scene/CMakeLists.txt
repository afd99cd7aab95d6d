baseplan_add_test(test_scenario_loader SOURCES test_scenario_loader.cpp LIBS baseplan::scene)
baseplan_add_test(test_collision_scene SOURCES test_collision_scene.cpp LIBS baseplan::scene)
baseplan_add_test(test_random_bin_targets SOURCES test_random_bin_targets.cpp LIBS baseplan::scene)
