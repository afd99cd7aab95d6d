baseplan_add_module(region
  SOURCES candidate_cache.cpp object_grasps.cpp region_builder.cpp region_io.cpp
    region_diagnosis.cpp
  PUBLIC baseplan::grid baseplan::grasp baseplan::ik baseplan::validity
  PRIVATE Threads::Threads nlohmann_json::nlohmann_json ${OpenCV_LIBS})
