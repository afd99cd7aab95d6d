baseplan_add_test(test_joint_grid SOURCES test_joint_grid.cpp LIBS baseplan::reach)
baseplan_add_test(test_reachability_db SOURCES test_reachability_db.cpp LIBS baseplan::reach baseplan::ik)
