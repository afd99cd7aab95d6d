baseplan_add_test(test_robot_model SOURCES test_robot_model.cpp LIBS baseplan::core)
baseplan_add_test(test_kinematics SOURCES test_kinematics.cpp LIBS baseplan::core)
