find_package(GTest REQUIRED)
add_subdirectory(test_utils)
# Each test folder registers its own gtest executables with baseplan_add_test().
foreach(dir core/common core/robot core/reach core/ik core/scene core/grasp core/region core/plan core/io
            perception/depth perception/render perception/cuboid perception/graspability
            perception/tags perception/octomap perception/session apps)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
if(BASEPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
