# `cmake --install`: headers, libraries, the tool, the CMake package
# (find_package(ominus 0.2 CONFIG)), a pkg-config file for the plain
# library, and a Debian package of the same tree (cpack -G DEB).
include(CMakePackageConfigHelpers)
set(OMINUS_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ominus")

# The library: ominus::ominus and ominus::oracle (Eigen only on the consumer's
# lines), each with the headers of its FILE_SET HEADERS.
install(TARGETS ominus_core ominus_oracle ominus_warnings EXPORT ominusTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ominusTargets NAMESPACE ominus:: DESTINATION ${OMINUS_CMAKE_DIR})

# The checks: ominus::verify, ominus::cli, the tool (RapidCheck and GoogleTest on their lines).
if(OMINUS_BUILD_VERIFY)
  install(TARGETS ominus_props ominus_verify ominus_cli ominus EXPORT ominusVerifyTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT ominusVerifyTargets NAMESPACE ominus:: DESTINATION ${OMINUS_CMAKE_DIR})
endif()

configure_package_config_file(cmake/ominusConfig.cmake.in "${PROJECT_BINARY_DIR}/ominusConfig.cmake"
                              INSTALL_DESTINATION ${OMINUS_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/ominusConfigVersion.cmake"
                                 COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/ominusConfig.cmake" "${PROJECT_BINARY_DIR}/ominusConfigVersion.cmake"
              cmake/OminusChecks.cmake cmake/checks_main.cpp.in cmake/tool_main.cpp.in cmake/FindSLEEF.cmake
        DESTINATION ${OMINUS_CMAKE_DIR})

# pkg-config: the plain library (Eigen through its own eigen3.pc).
configure_file(cmake/ominus.pc.in "${PROJECT_BINARY_DIR}/ominus.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/ominus.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES README.md LICENSE CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# cpack -G DEB: the same tree as a Debian package, with Debian's names for
# what the installed files need.
set(CPACK_PACKAGE_NAME ominus)
set(CPACK_PACKAGE_VENDOR "ominus")
set(CPACK_PACKAGE_CONTACT "ominus maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4), libsleef3, libgcc-s1, libquadmath0, libstdc++6")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "librapidcheck-dev, libgtest-dev")
if(TARGET ominus_python)  # the module is built for this interpreter, and imports numpy
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
      "python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}, python3-numpy, python3-pytest")
endif()
include(CPack)
