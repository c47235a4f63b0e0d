# Writes OUT, a header holding each rule file of rules/std/ that `@include <NAME>` reads, as a
# string constant (so an installed ontoplan needs no rule files beside it).
set(body "#pragma once\n// Generated from rules/std/ by rules/embed_rule_texts.cmake: do not edit.\n#include <string_view>\nnamespace ontoplan::rules::generated {\n")
foreach(pair "kJenaRdfsRules=jena_rdfs.rules" "kJenaOwlRules=jena_owl.rules")
  string(REPLACE "=" ";" parts "${pair}")
  list(GET parts 0 name)
  list(GET parts 1 file)
  file(READ "${DIR}/${file}" text)
  string(APPEND body "inline constexpr std::string_view ${name} = R\"ontoplan_rules(${text})ontoplan_rules\";\n")
endforeach()
string(APPEND body "}  // namespace ontoplan::rules::generated\n")
file(WRITE "${OUT}.tmp" "${body}")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
