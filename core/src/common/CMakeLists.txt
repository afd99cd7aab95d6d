# Errors, poses, atomic writes, number formatting, the XML nesting bound, PNG encoding;
# yaml_reader.h is private to core (scene and io use it).
find_package(PNG REQUIRED)
baseplan_add_module(common
  SOURCES atomic_file.cpp format.cpp input_file.cpp libpng_callbacks.cpp pose.cpp png_encode.cpp
          yaml_reader.cpp xml_nesting.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp PNG::PNG)
