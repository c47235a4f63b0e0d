# base: what every layer uses and that knows no domain: diagnostics with their source positions
# (file:line:column), whole-file reading, UTF-8 checks, the parsers' nesting limit, the
# process's memory, huge pages for big arrays, the log (spdlog, seen only by src/log.cpp).
# Depends on nothing of ontoplan's.
find_package(spdlog REQUIRED)
add_library(ontoplan_base
  src/diagnostic.cpp
  src/file_contents.cpp
  src/limits.cpp
  src/log.cpp
  src/memory.cpp
)
ontoplan_library(ontoplan_base base PC_REQUIRES spdlog)
target_link_libraries(ontoplan_base PRIVATE spdlog::spdlog)
