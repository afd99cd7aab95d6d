baseplan_add_test(test_tag_detector_real SOURCES test_tag_detector_real.cpp
                  LIBS baseplan::perception)
baseplan_add_test(test_tag_pose SOURCES test_tag_pose.cpp LIBS baseplan::perception)
baseplan_add_test(test_tray_localizer SOURCES test_tray_localizer.cpp
                  LIBS baseplan::perception)
