# The base grid and masks over it: the plain data between region and plan.
baseplan_add_module(grid
  SOURCES base_grid.cpp
  PUBLIC baseplan::common)
