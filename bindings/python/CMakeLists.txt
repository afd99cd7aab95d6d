# The pybind11 extension baseplan._baseplan (one submodule per C++ module), linked statically to
# the baseplan libraries, and its type stubs. Built by scikit-build-core from the top-level
# pyproject.toml (`pip install .`), or by hand with -DBASEPLAN_BUILD_PYTHON=ON
# -DPYBIND11_FINDPYTHON=ON -Dpybind11_DIR=$(python -m pybind11 --cmakedir).
#
# The package is assembled in the build folder (the .py files beside the extension), so that
# PYTHONPATH=<build>/bindings/python works without installing and pybind11-stubgen can import it:
# after every build of the extension the stubs baseplan/_baseplan/*.pyi are generated there
# (pybind11-stubgen from PyPI is required) and installed into the wheel with py.typed.
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.12 CONFIG REQUIRED)

execute_process(COMMAND ${Python_EXECUTABLE} -c "import pybind11_stubgen"
                RESULT_VARIABLE stubgen_missing OUTPUT_QUIET ERROR_QUIET)
if(stubgen_missing)
  message(FATAL_ERROR "bindings/python: pybind11-stubgen is needed to generate the type stubs: "
                      "${Python_EXECUTABLE} -m pip install pybind11-stubgen")
endif()

# No link-time optimisation: it makes the link of the large static libraries slow for no gain here
# (pybind11_add_module adds -flto only when CMAKE_INTERPROCEDURAL_OPTIMIZATION is undefined).
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_baseplan
  src/module.cpp
  src/bind_robot.cpp
  src/bind_scene.cpp
  src/bind_plan.cpp
  src/bind_pipeline.cpp
  src/bind_perception.cpp
  src/bind_session.cpp)
target_link_libraries(_baseplan PRIVATE baseplan::session baseplan::core)
target_compile_definitions(_baseplan PRIVATE BASEPLAN_VERSION="${PROJECT_VERSION}")
baseplan_warnings(_baseplan)

set(package_dir "${CMAKE_CURRENT_BINARY_DIR}/baseplan")
set_target_properties(_baseplan PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${package_dir}")
file(GLOB package_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/baseplan/*.py"
     "${CMAKE_CURRENT_SOURCE_DIR}/baseplan/py.typed")
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} "${package_dir}/${name}" COPYONLY)
endforeach()
add_custom_command(TARGET _baseplan POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E rm -rf "${package_dir}/_baseplan"
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
          ${Python_EXECUTABLE} -m pybind11_stubgen baseplan._baseplan
          -o "${CMAKE_CURRENT_BINARY_DIR}" --numpy-array-remove-parameters --exit-code
          # Defaults that are objects print as "<… object at 0x…>" or "<Enum.VALUE: n>": "..."
          --ignore-invalid-expressions "^<.*>$"
  COMMENT "Generating the type stubs baseplan/_baseplan/*.pyi"
  VERBATIM)

if(SKBUILD)
  # scikit-build-core: the extension and the stubs go into the wheel's baseplan/ package next to
  # the .py files (wheel.packages in pyproject.toml).
  install(TARGETS _baseplan LIBRARY DESTINATION baseplan)
  install(DIRECTORY "${package_dir}/_baseplan" DESTINATION baseplan FILES_MATCHING PATTERN "*.pyi")
endif()
