# What a user looks at: the top view (Cairo) and the HTML helpers of the reports.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
baseplan_add_module(report
  SOURCES top_view.cpp top_view_of.cpp html.cpp plan_report.cpp
  PUBLIC baseplan::pipeline
  PRIVATE PkgConfig::CAIRO)
