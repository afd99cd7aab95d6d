baseplan_add_test(test_session_loader SOURCES test_session_loader.cpp LIBS baseplan::io)
