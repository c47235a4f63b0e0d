# The layering check (ctest layering_check): every library includes only its own headers and
# those of the libraries it links directly, as its CMakeLists.txt declares them. A header that
# arrives through a transitive PUBLIC link (the planner reaching kb/ through pddl/) compiles but
# breaks the layering; this finds it. Run as
#   cmake -DSOURCE=<source dir> -DDEPS=<build dir>/layering -DFOLDERS="base;kb;..." -P CheckLayering.cmake
# DEPS holds, per folder, the LINK_LIBRARIES of its target (written at configure time).
cmake_minimum_required(VERSION 3.25)
set(failures 0)
foreach(folder IN LISTS FOLDERS)
  file(READ "${DEPS}/${folder}.deps" links)
  string(REGEX MATCHALL "ontoplan::[a-z_]+" declared "${links}")
  set(allowed ${folder})
  foreach(d IN LISTS declared)
    string(REPLACE "ontoplan::" "" d "${d}")
    list(APPEND allowed ${d})
  endforeach()
  file(GLOB_RECURSE files "${SOURCE}/${folder}/*.cpp" "${SOURCE}/${folder}/*.hpp")
  foreach(f IN LISTS files)
    file(STRINGS "${f}" includes REGEX "^#include \"ontoplan/[a-z_]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"ontoplan/([a-z_]+)/.*" "\\1" used "${line}")
      if(NOT used IN_LIST allowed)
        file(RELATIVE_PATH rel "${SOURCE}" "${f}")
        message(SEND_ERROR "${rel}: includes ontoplan/${used}/, but ${folder}/ links only "
                           "${declared} (declare the dependency, or keep the layering)")
        math(EXPR failures "${failures} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()
if(failures EQUAL 0)
  list(LENGTH FOLDERS n)
  message(STATUS "layering: the ${n} libraries include only what they link")
endif()
