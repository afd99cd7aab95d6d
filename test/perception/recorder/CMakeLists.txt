baseplan_add_test(test_session_recorder SOURCES test_session_recorder.cpp
                  LIBS baseplan::perception baseplan::io opencv_imgcodecs)
