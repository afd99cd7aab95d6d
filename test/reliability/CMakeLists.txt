# Kill and race test of the result writers (kill_and_race.py): build_reachability_db and
# plan_session killed at random moments and while they write, plan_session runs racing on an empty
# cache. A short campaign here (about 30 s); the issue's figures come from a longer one (see the
# script's --help). Not under the sanitizers: the kill moments are tuned to Release times.
# The runs are small so that the campaign stays short, yet long enough for every phase to be hit:
# a 0.6 rad database (2.6 M configurations, 15 MB, about 0.4 s to build: start-up, forward
# kinematics, sorting and writing each last tens of milliseconds or more) and plan_session at a
# 0.1 m grid (about 0.9 s: perception, regions, the cache writes and the result folder).
if(BASEPLAN_BUILD_APPS AND NOT BASEPLAN_SANITIZE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME test_kill_and_race
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/kill_and_race.py"
      --apps "$<TARGET_FILE_DIR:plan_session>" --repo "${PROJECT_SOURCE_DIR}"
      --iterations 4 --cache-kills 1 --races 2,4 --race-repeats 1 --race-kills 1
      --db-step 0.6 --grid-step 0.1)
  # Not RUN_SERIAL: the kill moments are drawn from reference runs it times itself at its start,
  # and every property it checks holds at any moment, so other tests running beside it only move
  # the moments. COST: among the first to start on a clean clone (its Release time is about 30 s).
  set_tests_properties(test_kill_and_race PROPERTIES TIMEOUT 600 COST 60)
endif()
