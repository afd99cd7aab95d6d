baseplan_add_test(test_tag_detector_real SOURCES test_tag_detector_real.cpp
                  LIBS baseplan::perception opencv_imgcodecs)
baseplan_add_test(test_tag_pose SOURCES test_tag_pose.cpp LIBS baseplan::perception)
baseplan_add_test(test_tray_localizer SOURCES test_tray_localizer.cpp
                  LIBS baseplan::perception)
# ctest starts the longest tests first when it has no timings of its own (a clean clone): COST is
# their relative time under ASan (seconds, measured at stop 20), so that -j 2 does not end with one
# long test running alone.
set_tests_properties(test_tag_pose PROPERTIES COST 180)
