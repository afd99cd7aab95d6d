# The core modules: one library target each (baseplan::<module>), no PCL, no AprilTag, no camera.
# The allowed dependencies between them are in docs/ARCHITECTURE.md and checked by
# test/architecture; each module's CMakeLists names its own.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)  # urdfdom reports parse problems through it
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Ceres REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)  # collision meshes of URDFs (robot/collision_mesh.h)
find_package(octomap REQUIRED)
# No imgcodecs: it loads GDAL and about 140 other libraries (0.1 s at every tool start); core writes
# PNG with libpng (common/png_encode.h).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

# In dependency order.
baseplan_add_subdirectories("${CMAKE_CURRENT_SOURCE_DIR}/src"
  common robot grasp grid validity reach ik region scene io plan pipeline report)

# baseplan::core: every core module (for users who want all of it).
add_library(baseplan_core INTERFACE)
target_link_libraries(baseplan_core INTERFACE baseplan::common baseplan::robot baseplan::grasp
  baseplan::grid baseplan::validity baseplan::reach baseplan::ik baseplan::region baseplan::scene
  baseplan::io baseplan::plan baseplan::pipeline baseplan::report)
set_target_properties(baseplan_core PROPERTIES EXPORT_NAME core)
add_library(baseplan::core ALIAS baseplan_core)
set_property(GLOBAL APPEND PROPERTY BASEPLAN_MODULE_TARGETS baseplan_core)
