# base: what every layer uses and that knows no domain: diagnostics with their source positions
# (file:line:column), whole-file reading, UTF-8 checks, the parsers' nesting limit, the
# process's memory, huge pages for big arrays. Depends on nothing of ontoplan's.
add_library(ontoplan_base
  src/diagnostic.cpp
  src/file_contents.cpp
  src/limits.cpp
  src/memory.cpp
)
ontoplan_library(ontoplan_base base)
