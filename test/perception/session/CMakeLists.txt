baseplan_add_test(test_session_perception SOURCES test_session_perception.cpp
                  LIBS baseplan::session baseplan::io opencv_imgcodecs)
baseplan_add_test(test_session_overlays SOURCES test_session_overlays.cpp
                  LIBS baseplan::session baseplan::io opencv_imgcodecs)
