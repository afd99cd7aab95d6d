# Fuzz harnesses of the loaders (scripts/fuzz says how to run them). Each fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput and is built
#  - with BASEPLAN_FUZZ=ON (clang): as the libFuzzer program fuzz_<name> (run by scripts/fuzz);
#  - otherwise: as fuzz_<name>_replay (replay_main.cpp) with a ctest fuzz_<name>_regression that
#    runs it on its seeds from data/ (seeds.txt) and on its regression corpus corpus/<name>/ (every
#    input a fuzz run found crashing, hanging or leaking, kept after the fix).
set(BASEPLAN_FUZZ_HARNESSES scenario session database depth camera_yaml urdf allowed_collisions
    octree srdf)
set(fuzz_libs_scenario baseplan::scene)
set(fuzz_libs_session baseplan::io)
set(fuzz_libs_database baseplan::reach)
set(fuzz_libs_depth baseplan::perception)
set(fuzz_libs_camera_yaml baseplan::perception)
set(fuzz_libs_urdf baseplan::robot)
set(fuzz_libs_allowed_collisions baseplan::scene)
set(fuzz_libs_srdf baseplan::scene)
set(fuzz_libs_octree baseplan::scene ${OCTOMAP_LIBRARIES})

file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt" seed_lines REGEX "^[a-z_]+ ")
add_custom_target(fuzz_all)
foreach(name ${BASEPLAN_FUZZ_HARNESSES})
  set(seeds "")
  foreach(line ${seed_lines})
    string(REGEX MATCH "^([a-z_]+) (.+)$" _ "${line}")
    if(CMAKE_MATCH_1 STREQUAL name)
      list(APPEND seeds "${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_2}")
    endif()
  endforeach()
  if(BASEPLAN_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_${name}_replay)
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME fuzz_${name}_regression
             COMMAND ${target} ${seeds} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
    set_tests_properties(fuzz_${name}_regression PROPERTIES TIMEOUT 300 LABELS fuzz)
    baseplan_sanitizer_environment(fuzz_${name}_regression)
  endif()
  target_link_libraries(${target} PRIVATE ${fuzz_libs_${name}})
  if(name STREQUAL "octree")
    target_include_directories(${target} SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  endif()
  target_compile_definitions(${target} PRIVATE BASEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  baseplan_warnings(${target})
  add_dependencies(fuzz_all ${target})
endforeach()
