# What `cmake --install` puts under the prefix, and the Debian packages `cpack -G DEB` makes:
#   ontoplan      bin/ontoplan and share/ontoplan (rules, PDDL domains and maps, scenarios,
#                 examples), the runtime libraries it needs found by dpkg-shlibdeps;
#   ontoplan-dev  the static libraries, their headers, the CMake package and pkg-config files,
#                 depending on the Debian -dev packages their headers and links need.
include(CMakePackageConfigHelpers)

install(DIRECTORY rules/auv rules/std DESTINATION ${ONTOPLAN_INSTALL_DATADIR}/rules
        COMPONENT runtime)
install(DIRECTORY pddl/domains DESTINATION ${ONTOPLAN_INSTALL_DATADIR}/pddl COMPONENT runtime)
install(DIRECTORY sim/scenarios DESTINATION ${ONTOPLAN_INSTALL_DATADIR}/sim COMPONENT runtime)
install(DIRECTORY data/examples DESTINATION ${ONTOPLAN_INSTALL_DATADIR}/data COMPONENT runtime)
install(DIRECTORY examples/embed DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples COMPONENT dev
        PATTERN "build" EXCLUDE)

set(ONTOPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ontoplan)
install(EXPORT ontoplanTargets NAMESPACE ontoplan:: DESTINATION ${ONTOPLAN_CMAKE_DIR}
        COMPONENT dev)
configure_package_config_file(cmake/ontoplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ontoplanConfig.cmake
  INSTALL_DESTINATION ${ONTOPLAN_CMAKE_DIR}
  PATH_VARS ONTOPLAN_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ontoplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ontoplanConfig.cmake
              ${PROJECT_BINARY_DIR}/ontoplanConfigVersion.cmake
        DESTINATION ${ONTOPLAN_CMAKE_DIR} COMPONENT dev)

set(CPACK_PACKAGE_NAME ontoplan)
set(CPACK_PACKAGE_VENDOR "ontoplan")
set(CPACK_PACKAGE_CONTACT "ontoplan developers <ontoplan@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "knowledge engine for autonomous robots: ontology, rules and a temporal planner")
set(CPACK_PACKAGE_INSTALL_DIRECTORY ontoplan)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
# The executable without its debug information; the static libraries keep their symbols.
set(CPACK_STRIP_FILES ${CMAKE_INSTALL_BINDIR}/ontoplan)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME ontoplan)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME ontoplan-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "ontoplan (= ${PROJECT_VERSION}), cmake (>= 3.25), pkg-config, libboost-dev (>= 1.74), libeigen3-dev, libsqlite3-dev, libserd-dev, libraptor2-dev, libtomlplusplus-dev, libpcre2-dev, libssl-dev, liboctomap-dev, libompl-dev, libgmp-dev, libmpfr-dev")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "the ontoplan command: knowledge base, rules, PDDL compiler, temporal planner, mission")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "ontoplan's static libraries, headers, CMake package and pkg-config files")
include(CPack)
