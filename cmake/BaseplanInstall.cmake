# install() and export of every module target, so that C++ users can
#   find_package(baseplan REQUIRED)
#   target_link_libraries(app PRIVATE baseplan::pipeline)   # or baseplan::core, baseplan::session…
# against an installed tree (test/cmake_export builds such a project in ctest).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(baseplan_targets GLOBAL PROPERTY BASEPLAN_MODULE_TARGETS)
install(TARGETS ${baseplan_targets} EXPORT baseplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/core/include/" "${PROJECT_SOURCE_DIR}/perception/include/"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT baseplanTargets NAMESPACE baseplan::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/baseplan)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/baseplanConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/baseplanConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/baseplan)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/baseplanConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/baseplanConfig.cmake"
  "${PROJECT_BINARY_DIR}/baseplanConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/baseplan)
