#pragma once
// Reading rule files in Apache Jena's rule syntax.
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/rules/ast.hpp"
#include "ontoplan/rules/builtin_catalog.hpp"

namespace ontoplan::rules {

/// Reads a rule file and the files it includes: `@prefix p: <iri>` and `@include <file>`
/// (each ended by a period), comments (`#` and `//`), rules `[name: body -> head]` and the
/// unbracketed form `body -> head` ended by a period, backward rules `[head <- body]` (run
/// forward). Terms: `?vars`, `<iri>`, `prefix:local`, strings in single or double quotes, typed
/// `"v"^^xsd:double` or tagged `"t"@en`, numbers, `true`/`false`, functors `f(?a, 'x')` as
/// objects. An include of the names RDFS, OWL, OWLMicro and OWLMini reads rules/std/. The
/// rules are then checked (unknown builtins, wrong arity, unbound head variables, variables a test
/// uses but nothing binds, negation that is not stratifiable). Throws base::InputError with every
/// error of every file, each as file:line:column: message.
RuleSet parseRuleFile(const std::string& path,
                      const BuiltinCatalog& builtins = BuiltinCatalog::standard());

/// Where an `@include`'s text comes from: given the path the parser would read (relative ones
/// joined to the including file's folder), its text, or nothing to read the file from disk.
using IncludeReader = std::function<std::optional<std::string>(const std::string& path)>;

/// The same for text; `@include` paths are relative to `baseDir`.
RuleSet parseRuleText(std::string_view text, std::string_view name,
                      const std::string& baseDir = ".",
                      const BuiltinCatalog& builtins = BuiltinCatalog::standard(),
                      const IncludeReader& includes = {});

}  // namespace ontoplan::rules
