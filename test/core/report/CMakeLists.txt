baseplan_add_test(test_report_html SOURCES test_html.cpp LIBS baseplan::report)
