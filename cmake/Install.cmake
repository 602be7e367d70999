include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ${PM_MODULE_TARGETS} periodmatrix EXPORT periodmatrixTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION include/periodmatrix)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/lib/ DESTINATION include/periodmatrix
  FILES_MATCHING PATTERN "*.hpp")
install(EXPORT periodmatrixTargets NAMESPACE periodmatrix::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/periodmatrix)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/periodmatrixConfig.cmake.in
  ${CMAKE_BINARY_DIR}/periodmatrixConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/periodmatrix)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/periodmatrixConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/periodmatrixConfig.cmake ${CMAKE_BINARY_DIR}/periodmatrixConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/periodmatrix)
