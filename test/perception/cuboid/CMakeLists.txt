find_package(PCL REQUIRED COMPONENTS common io segmentation)
baseplan_add_test(test_cuboid_fit SOURCES test_cuboid_fit.cpp LIBS baseplan::perception)
baseplan_add_test(test_plane_fit_real SOURCES test_plane_fit_real.cpp
                  LIBS baseplan::perception ${PCL_LIBRARIES} NO_PCH)
target_include_directories(test_plane_fit_real SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(test_plane_fit_real PRIVATE ${PCL_DEFINITIONS})
