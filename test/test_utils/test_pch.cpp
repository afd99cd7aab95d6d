// The translation unit of baseplan_test_pch (test_utils/CMakeLists.txt): its only purpose is the
// precompiled header that every test executable reuses. Nothing links it.
