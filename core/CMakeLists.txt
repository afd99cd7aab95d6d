# baseplan::core — robot, reach, scene, grasp, region, plan, io. No PCL, no AprilTag.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Ceres REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)

add_library(baseplan_core STATIC)
add_library(baseplan::core ALIAS baseplan_core)
target_include_directories(baseplan_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(baseplan_core SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(baseplan_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE urdfdom::urdfdom_model yaml-cpp nlohmann_json::nlohmann_json Ceres::ceres
          ${orocos_kdl_LIBRARIES} fcl ${OCTOMAP_LIBRARIES} ${OpenCV_LIBS})
baseplan_warnings(baseplan_core)

# Each module lists its own sources (target_sources) in core/src/<module>/CMakeLists.txt.
foreach(module common robot reach ik scene grasp region plan io)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt")
    add_subdirectory(src/${module})
  endif()
endforeach()
