baseplan_add_test(test_hand_model SOURCES test_hand_model.cpp LIBS baseplan::perception)
baseplan_add_test(test_graspability SOURCES test_graspability.cpp
                  LIBS baseplan::perception TIMEOUT 120)
baseplan_add_test(test_graspability_real SOURCES test_graspability_real.cpp
                  LIBS baseplan::perception TIMEOUT 120)
baseplan_add_test(test_grasp_union SOURCES test_grasp_union.cpp
                  LIBS baseplan::perception)
