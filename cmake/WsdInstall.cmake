# cmake --install (README, "Install and find_package"): the family libraries and their headers, the
# `wsd` command, the Python module (when built) and a package configuration with wsd:: targets
# (wsd::core, wsd::moments, …), for find_package(wsd) in other projects.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(wsd_libraries GLOBAL PROPERTY WSD_FAMILY_LIBRARIES)
list(APPEND wsd_libraries wsd_cli)
foreach(library ${wsd_libraries})
  string(REGEX REPLACE "^wsd_" "" family ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${family})
endforeach()
install(TARGETS ${wsd_libraries} EXPORT wsdTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS wsd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/wsd DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT wsdTargets NAMESPACE wsd:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wsd)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/wsdConfig.cmake.in ${PROJECT_BINARY_DIR}/wsdConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wsd)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/wsdConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/wsdConfig.cmake ${PROJECT_BINARY_DIR}/wsdConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wsd)
if(TARGET wsd_python)
  # Debian's interpreter searches <prefix>/lib/python3.X/dist-packages for prefix /usr/local.
  set(WSD_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE STRING "Install folder of the wsd Python module, relative to the prefix")
  install(TARGETS wsd_python LIBRARY DESTINATION ${WSD_PYTHON_INSTALL_DIR})
  install(FILES ${PROJECT_SOURCE_DIR}/python/wsd.pyi DESTINATION ${WSD_PYTHON_INSTALL_DIR})
  install(FILES ${PROJECT_SOURCE_DIR}/python/wsd.pyi DESTINATION ${WSD_PYTHON_INSTALL_DIR}/wsd-stubs RENAME __init__.pyi)
endif()
