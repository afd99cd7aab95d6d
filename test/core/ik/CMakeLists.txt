baseplan_add_test(test_arm_chain SOURCES test_arm_chain.cpp LIBS baseplan::core)
baseplan_add_test(test_ik_refine SOURCES test_ik_refine.cpp LIBS baseplan::core)
baseplan_add_test(test_kdl_ik_solver SOURCES test_kdl_ik_solver.cpp LIBS baseplan::core)
baseplan_add_test(test_dls_ik SOURCES test_dls_ik.cpp LIBS baseplan::core)
