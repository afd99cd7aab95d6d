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
step("configure consumer" ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/consumer" -G "${GENERATOR}"
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_C_COMPILER=${C_COMPILER})
step("build consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer")
step("run consumer" "${WORK_DIR}/consumer/baseplan_consumer" "${SOURCE_DIR}/data/robots/fetch/fetch.urdf")
if(NOT step_output MATCHES "plan: 1 stop")
  message(FATAL_ERROR "run consumer: unexpected output:\n${step_output}")
endif()
message(STATUS "consumer said: ${step_output}")
