# The configuration-checker interface the region builder asks and the scene implements.
baseplan_add_module(validity HEADER_ONLY
  PUBLIC Eigen3::Eigen)
