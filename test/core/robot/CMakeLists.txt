baseplan_add_test(test_robot_model SOURCES test_robot_model.cpp LIBS baseplan::robot)
baseplan_add_test(test_kinematics SOURCES test_kinematics.cpp LIBS baseplan::robot)
baseplan_add_test(test_arm_chain SOURCES test_arm_chain.cpp LIBS baseplan::robot baseplan::ik)
