find_package(nlohmann_json REQUIRED)
baseplan_add_test(test_scenario_planning SOURCES test_scenario_planning.cpp LIBS baseplan::pipeline)
baseplan_add_test(test_planning_resources SOURCES test_planning_resources.cpp LIBS baseplan::pipeline GTest::gmock)
baseplan_add_test(test_region_cache SOURCES test_region_cache.cpp LIBS baseplan::pipeline)
baseplan_add_test(test_region_border_search SOURCES test_region_border_search.cpp LIBS baseplan::pipeline)
baseplan_add_test(test_plan_document SOURCES test_plan_document.cpp LIBS baseplan::pipeline
                  nlohmann_json::nlohmann_json)
baseplan_add_test(test_region_ik_choice SOURCES test_region_ik_choice.cpp LIBS baseplan::pipeline GTest::gmock)
baseplan_add_test(test_gripper_regions SOURCES test_gripper_regions.cpp LIBS baseplan::pipeline)
