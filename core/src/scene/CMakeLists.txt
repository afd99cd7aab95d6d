baseplan_add_module(scene
  SOURCES scene.cpp scenario_loader.cpp object_grid.cpp robot_description.cpp allowed_collisions.cpp
          srdf.cpp finger_joints.cpp
          robot_geometry.cpp collision_scene.cpp obb_prefilter.cpp
          collision_primitives.cpp octree_file.cpp
          random_bin_targets.cpp planning_task.cpp
  PUBLIC baseplan::robot baseplan::grasp baseplan::validity
  PRIVATE yaml-cpp fcl urdfdom::urdfdom_model ${OCTOMAP_LIBRARIES})
target_include_directories(baseplan_scene SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
