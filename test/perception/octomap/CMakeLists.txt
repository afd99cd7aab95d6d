find_package(octomap REQUIRED)
baseplan_add_test(test_octomap_builder SOURCES test_octomap_builder.cpp
                  LIBS baseplan::perception ${OCTOMAP_LIBRARIES})
target_include_directories(test_octomap_builder SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
