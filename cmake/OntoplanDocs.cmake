# `docs`: the API reference from the public headers, by Doxygen (Debian's doxygen), into
# <build>/docs/html; not part of the default build.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_OUTPUT ${PROJECT_BINARY_DIR}/docs)
  set(DOXYGEN_STRIP "")
  set(DOXYGEN_INPUT "")
  foreach(lib kb sparql rules reasoner knowledge pddl planner geometry sim)
    string(APPEND DOXYGEN_INPUT " ${ONTOPLAN_SOURCE_DIR}/${lib}/include")
    string(APPEND DOXYGEN_STRIP " ${ONTOPLAN_SOURCE_DIR}/${lib}/include")
  endforeach()
  file(MAKE_DIRECTORY ${DOXYGEN_OUTPUT})
  configure_file(docs/Doxyfile.in ${PROJECT_BINARY_DIR}/docs/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E make_directory ${DOXYGEN_OUTPUT}
    COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/docs/Doxyfile
    COMMENT "API reference: ${DOXYGEN_OUTPUT}/html/index.html"
    VERBATIM)
endif()
if(DOXYGEN_FOUND AND ONTOPLAN_BUILD_TESTS AND NOT ONTOPLAN_SANITIZE)
  # The reference builds without a warning (a comment Doxygen misreads is a wrong page).
  add_test(NAME api_docs COMMAND bash -c
    "'${DOXYGEN_EXECUTABLE}' '${PROJECT_BINARY_DIR}/docs/Doxyfile' && if [ -s '${DOXYGEN_OUTPUT}/warnings.txt' ]; then cat '${DOXYGEN_OUTPUT}/warnings.txt'; exit 1; fi")
endif()
