# Errors, poses, atomic writes, number formatting, the XML nesting bound; yaml_reader.h is private
# to core (scene and io use it).
baseplan_add_module(common
  SOURCES atomic_file.cpp format.cpp input_file.cpp pose.cpp yaml_reader.cpp xml_nesting.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp)
