# How a library of ontoplan is installed: its public headers, the static archive, its entry in
# the CMake package (ontoplan::<name>) and a pkg-config file (ontoplan-<name>.pc).
include(GNUInstallDirs)

# ontoplan_library(TARGET NAME [PC_REQUIRES modules...] [PC_LIBS flags...])
# The target's include/ folder is its public interface, in the build tree and once installed.
# PC_REQUIRES are pkg-config modules the library needs (its ontoplan dependencies included);
# PC_LIBS are linker flags for what has no pkg-config file.
function(ontoplan_library target name)
  cmake_parse_arguments(ARG "" "" "PC_REQUIRES;PC_LIBS" ${ARGN})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(ontoplan::${name} ALIAS ${target})
  install(TARGETS ${target} EXPORT ontoplanTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
  list(JOIN ARG_PC_REQUIRES " " PC_REQUIRES)
  list(JOIN ARG_PC_LIBS " " PC_LIBS)
  # Relocatable: the prefix is found from where the .pc file lies (cmake --install --prefix).
  file(RELATIVE_PATH PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
  string(REGEX REPLACE "/$" "" PC_TO_PREFIX "${PC_TO_PREFIX}")
  set(PC_NAME ${name})
  set(PC_LIBRARY ${target})
  configure_file(${ONTOPLAN_SOURCE_DIR}/cmake/ontoplan-library.pc.in
                 ${PROJECT_BINARY_DIR}/pkgconfig/ontoplan-${name}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/ontoplan-${name}.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
endfunction()
