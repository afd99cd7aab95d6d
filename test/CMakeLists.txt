find_package(GTest REQUIRED)
add_subdirectory(test_utils)
# Each test folder registers its own gtest executables with baseplan_add_test().
baseplan_add_subdirectories("${CMAKE_CURRENT_SOURCE_DIR}"
  core/common core/robot core/grasp core/grid core/reach core/ik core/scene core/region core/plan core/io
  core/pipeline core/report perception/depth perception/render perception/cuboid perception/graspability
  perception/tags perception/octomap perception/recorder perception/session apps architecture cmake_export fuzz schema
  reliability)
if(BASEPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
