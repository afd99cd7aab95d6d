# Run by ctest (see CMakeLists.txt): install into a fresh prefix, build the consumer against it, run
# it. Fails with the step's output when any step fails.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/lib/cmake/baseplan/baseplanConfig.cmake")
  message(FATAL_ERROR "install: no baseplanConfig.cmake under ${prefix}")
endif()
# A sanitizer build installs instrumented static libraries: the consumer is built the same way
# (runtime, and Eigen on plain malloc as in the top-level CMakeLists.txt).
set(consumer_flags "")
if(SANITIZE)
  set(consumer_flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
                     "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
step("configure consumer" ${CMAKE_COMMAND} ${consumer_flags} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/consumer" -G "${GENERATOR}"
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_C_COMPILER=${C_COMPILER})
step("build consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer")
step("run consumer" "${WORK_DIR}/consumer/baseplan_consumer" "${SOURCE_DIR}/data/robots/fetch/fetch.urdf")
if(NOT step_output MATCHES "plan: 1 stop")
  message(FATAL_ERROR "run consumer: unexpected output:\n${step_output}")
endif()
message(STATUS "consumer said: ${step_output}")
