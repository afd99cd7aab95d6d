# The pybind11 extension baseplan._baseplan (submodules robot, reach, ik, scene, grasp, region, plan,
# perception), linked statically to baseplan::core and baseplan::perception. Built by
# scikit-build-core from the top-level pyproject.toml (`pip install .`), or by hand with
# -DBASEPLAN_BUILD_PYTHON=ON -DPYBIND11_FINDPYTHON=ON -Dpybind11_DIR=$(python -m pybind11 --cmakedir).
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.12 CONFIG REQUIRED)
find_package(octomap REQUIRED)  # perception's octomap_builder.h includes octomap/OcTree.h

# No link-time optimisation: it makes the link of the large static libraries slow for no gain here
# (pybind11_add_module adds -flto only when CMAKE_INTERPROCEDURAL_OPTIMIZATION is undefined).
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_baseplan
  src/module.cpp
  src/bind_robot.cpp
  src/bind_scene.cpp
  src/bind_plan.cpp
  src/bind_pipeline.cpp
  src/bind_perception.cpp)
target_include_directories(_baseplan SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(_baseplan PRIVATE baseplan::session baseplan::core)
target_compile_definitions(_baseplan PRIVATE BASEPLAN_VERSION="${PROJECT_VERSION}")
baseplan_warnings(_baseplan)

if(SKBUILD)
  # scikit-build-core: the extension goes into the wheel's baseplan/ package next to the .py files.
  install(TARGETS _baseplan LIBRARY DESTINATION baseplan)
else()
  # In-tree builds: put the extension beside the pure-Python package copy in the build folder, so
  # PYTHONPATH=<build>/bindings/python works without installing.
  file(GLOB _baseplan_py CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/baseplan/*.py")
  set_target_properties(_baseplan PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                             "${CMAKE_CURRENT_BINARY_DIR}/baseplan")
  foreach(f ${_baseplan_py})
    get_filename_component(name ${f} NAME)
    configure_file(${f} "${CMAKE_CURRENT_BINARY_DIR}/baseplan/${name}" COPYONLY)
  endforeach()
endif()
