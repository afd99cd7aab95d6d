baseplan_add_test(test_base_grid SOURCES test_base_grid.cpp LIBS baseplan::grid)
