baseplan_add_module(plan
  SOURCES distance.cpp execution_check.cpp floor_map.cpp inscribed_circle.cpp intersections.cpp
          expected_time.cpp mask_spacing_sweep.cpp plan.cpp plan_writer.cpp route.cpp stop_selection.cpp
          success_probability.cpp
          update_schemes.cpp
  PUBLIC baseplan::grid
  PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS})
