cmake_minimum_required(VERSION 3.25)
project(ontoplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # The sloppiness lets ccache cache the files compiled with a precompiled header.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${CCACHE_PROGRAM})
endif()

option(ONTOPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ONTOPLAN_BUILD_TESTS "Build the test suite" ON)
option(ONTOPLAN_BUILD_BENCH "Build the benchmarks" ON)
option(ONTOPLAN_FUZZ "Build the libFuzzer targets (clang; sanitizers on)" OFF)
# Unity build: each target's files compiled in batches of 8, so the headers every file includes
# (the standard library, Eigen, CLI11, GoogleTest) are parsed and their inline code compiled once
# per batch. A clean build of the default preset takes 182 s instead of 448 s on two cores; an
# edit recompiles its batch. Files a batch must not share (cpp-httplib's macros) opt out with
# SKIP_UNITY_BUILD_INCLUSION.
option(ONTOPLAN_UNITY_BUILD "Compile each target's files in batches (unity build)" ON)
if(ONTOPLAN_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
  # GCC takes the batch file for the main file, so a test fixture in one test file's anonymous
  # namespace looks like a header's type using it; the warning says nothing about the code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-subobject-linkage)
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports impossible memcpy sizes inside std::string at -O2/-O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(ONTOPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ONTOPLAN_SANITIZE)
  # UBSan without its four checks on every memory access: null, object-size and pointer-overflow
  # overlap what ASan reports (a null or out-of-bounds access), and alignment is not a fault on
  # x86_64. They cost a third of the sanitised build (the geometry batch: 57-75 s with them,
  # 37-41 s without); what stays is UBSan's own ground: signed overflow, shifts, bounds of
  # arrays, enum and bool values, a missing return, float-to-int casts, vptr.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -fno-sanitize=null,object-size,pointer-overflow,alignment)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its own offset-aligned malloc; libompl (not sanitised) frees
  # Eigen matrices with plain free, and the inline Eigen functions both sides share resolve to
  # one copy, so the two must agree: keep the system allocator (16-byte aligned on x86_64).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# Shared across the project: where the shipped data files live, for tests and the demo.
set(ONTOPLAN_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
include(cmake/OntoplanPackage.cmake)
# Where the installed binary finds its data, relative to the prefix (share/ontoplan).
set(ONTOPLAN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/ontoplan)

add_subdirectory(base)
# geometry/ first, though it depends on nothing here: Ninja starts jobs in the order targets are
# defined, and its two longest compiles (the batch with circle_fit.cpp, Eigen's solvers, and
# the CGAL file; 129 s and 68 s under ASan) then start at once instead of after kb/.
add_subdirectory(geometry)
add_subdirectory(kb)
add_subdirectory(sparql)
add_subdirectory(rules)
add_subdirectory(reasoner)
add_subdirectory(knowledge)
add_subdirectory(pddl)
add_subdirectory(compiler)
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(cli)
if(ONTOPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
# What each library links, for the layering check (tests/: layering_check).
set(ONTOPLAN_LIBRARY_FOLDERS base kb sparql rules reasoner knowledge pddl compiler planner geometry
    sim cli)
foreach(folder IN LISTS ONTOPLAN_LIBRARY_FOLDERS)
  set(target ontoplan_${folder})
  if(folder STREQUAL "cli")
    set(target ontoplan)
  endif()
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/layering/${folder}.deps
       CONTENT "$<TARGET_PROPERTY:${target},LINK_LIBRARIES>\n")
endforeach()
include(cmake/OntoplanInstall.cmake)

if(ONTOPLAN_BUILD_TESTS OR ONTOPLAN_BUILD_BENCH)
  add_subdirectory(tests/oracle)
endif()
if(ONTOPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ONTOPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/OntoplanDocs.cmake)
