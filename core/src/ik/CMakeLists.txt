baseplan_add_module(ik
  SOURCES analytic_ik.cpp ceres_refine.cpp db_ik_query.cpp dls_ik.cpp filtered_ik.cpp kdl_ik_solver.cpp refined_ik.cpp
  PUBLIC baseplan::reach baseplan::robot
  PRIVATE Ceres::ceres ${orocos_kdl_LIBRARIES})
target_include_directories(baseplan_ik SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
