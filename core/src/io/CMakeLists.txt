baseplan_add_module(io
  SOURCES session_loader.cpp
  PUBLIC baseplan::scene
  PRIVATE yaml-cpp)
