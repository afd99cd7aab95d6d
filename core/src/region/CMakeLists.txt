target_sources(baseplan_core PRIVATE
  base_grid.cpp
  region_builder.cpp
  region_io.cpp
  filtered_ik.cpp
  random_bin_targets.cpp
  refined_ik.cpp
)
