# baseplan::perception — depth data, synthetic rendering, cuboid fitting, graspability, AprilTag, OctoMap.
# Depends on baseplan::core, never the other way round. PCL/AprilTag types stay in this module's sources.
find_package(PCL REQUIRED COMPONENTS common io filters segmentation search kdtree sample_consensus features)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(apriltag REQUIRED)
find_package(Ceres REQUIRED)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(baseplan_perception STATIC)
add_library(baseplan::perception ALIAS baseplan_perception)
target_include_directories(baseplan_perception PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(baseplan_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(baseplan_perception PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(baseplan_perception
  PUBLIC baseplan::core ${OpenCV_LIBS}
  PRIVATE ${PCL_LIBRARIES} apriltag::apriltag apriltag::apriltag-utils Ceres::ceres ${OCTOMAP_LIBRARIES} yaml-cpp
          nlohmann_json::nlohmann_json)
baseplan_warnings(baseplan_perception)

foreach(module depth render cuboid graspability tags octomap session pipeline)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt")
    add_subdirectory(src/${module})
  endif()
endforeach()
