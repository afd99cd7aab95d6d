baseplan_add_test(test_scenario_loader SOURCES test_scenario_loader.cpp LIBS baseplan::scene)
baseplan_add_test(test_collision_scene SOURCES test_collision_scene.cpp LIBS baseplan::scene fcl)
baseplan_add_test(test_query_record SOURCES test_query_record.cpp LIBS baseplan::validity)
baseplan_add_test(test_random_bin_targets SOURCES test_random_bin_targets.cpp LIBS baseplan::scene)
# The internal OBB pre-test, compiled in with its source (not part of the public API).
baseplan_add_test(test_obb_prefilter
  SOURCES test_obb_prefilter.cpp ${PROJECT_SOURCE_DIR}/core/src/scene/obb_prefilter.cpp
  LIBS fcl baseplan::common)
target_include_directories(test_obb_prefilter PRIVATE ${PROJECT_SOURCE_DIR}/core/src/scene)
baseplan_add_test(test_robot_description SOURCES test_robot_description.cpp LIBS baseplan::scene)
# Mesh collision geometry, with the internal FCL geometry builder compiled in.
baseplan_add_test(test_collision_mesh
  SOURCES test_collision_mesh.cpp ${PROJECT_SOURCE_DIR}/core/src/scene/robot_geometry.cpp
  LIBS baseplan::robot fcl)
target_include_directories(test_collision_mesh PRIVATE ${PROJECT_SOURCE_DIR}/core/src/scene)
baseplan_add_test(test_srdf SOURCES test_srdf.cpp LIBS baseplan::scene GTest::gmock)
baseplan_add_test(test_gripper SOURCES test_gripper.cpp LIBS baseplan::scene GTest::gmock)
baseplan_add_test(test_octree_file SOURCES test_octree_file.cpp
                  LIBS baseplan::scene ${OCTOMAP_LIBRARIES} GTest::gmock)
target_include_directories(test_octree_file SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
