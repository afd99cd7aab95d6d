baseplan_add_test(test_pose SOURCES test_pose.cpp LIBS baseplan::common)
baseplan_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS baseplan::common)
# The strict YAML reader is private to core (core/src/common/yaml_reader.h): the test includes it
# by path and links yaml-cpp itself.
find_package(yaml-cpp REQUIRED)
baseplan_add_test(test_strict_input SOURCES test_strict_input.cpp LIBS baseplan::common yaml-cpp)
# Checked against TinyXML, the parser the bound protects (urdfdom's and the SRDF reader's).
baseplan_add_test(test_xml_nesting SOURCES test_xml_nesting.cpp
                  LIBS baseplan::common baseplan::robot tinyxml GTest::gmock)
# Decoded again by OpenCV's imgcodecs, the second method (the library links only libpng).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
baseplan_add_test(test_png_encode SOURCES test_png_encode.cpp LIBS baseplan::common ${OpenCV_LIBS})
baseplan_add_test(test_format SOURCES test_format.cpp LIBS baseplan::common)
