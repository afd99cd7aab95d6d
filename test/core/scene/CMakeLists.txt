baseplan_add_test(test_scenario_loader SOURCES test_scenario_loader.cpp LIBS baseplan::scene)
baseplan_add_test(test_collision_scene SOURCES test_collision_scene.cpp LIBS baseplan::scene fcl)
baseplan_add_test(test_random_bin_targets SOURCES test_random_bin_targets.cpp LIBS baseplan::scene)
# The internal OBB pre-test, compiled in with its source (not part of the public API).
baseplan_add_test(test_obb_prefilter
  SOURCES test_obb_prefilter.cpp ${PROJECT_SOURCE_DIR}/core/src/scene/obb_prefilter.cpp
  LIBS fcl baseplan::common)
target_include_directories(test_obb_prefilter PRIVATE ${PROJECT_SOURCE_DIR}/core/src/scene)
