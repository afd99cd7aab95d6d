baseplan_add_test(test_ceres_refine SOURCES test_ceres_refine.cpp LIBS baseplan::ik)
baseplan_add_test(test_kdl_ik_solver SOURCES test_kdl_ik_solver.cpp LIBS baseplan::ik)
baseplan_add_test(test_dls_ik SOURCES test_dls_ik.cpp LIBS baseplan::ik)
baseplan_add_test(test_refined_ik SOURCES test_refined_ik.cpp LIBS baseplan::ik)
