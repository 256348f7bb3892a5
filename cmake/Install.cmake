include(CMakePackageConfigHelpers)

install(EXPORT autoscanTargets NAMESPACE autoscan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autoscan)
configure_package_config_file(cmake/autoscanConfig.cmake.in
  "${PROJECT_BINARY_DIR}/autoscanConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autoscan)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/autoscanConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/autoscanConfig.cmake" "${PROJECT_BINARY_DIR}/autoscanConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autoscan)
install(DIRECTORY worlds robots DESTINATION ${CMAKE_INSTALL_DATADIR}/autoscan)
# The experiment report's script (autoscan experiment report runs it from the data folder).
install(FILES tools/experiment_report.py tools/tune_report.py tools/soak_report.py tools/plotting.py DESTINATION ${CMAKE_INSTALL_DATADIR}/autoscan/tools)
