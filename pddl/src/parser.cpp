#include "ontoplan/pddl/parser.hpp"

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/check.hpp"
#include "reader.hpp"
#include "sexpr.hpp"

namespace ontoplan::pddl {

Domain parseDomain(std::string_view text, std::string_view file) {
  auto tree = detail::readSExpressions(text, file);
  detail::Reader reader(tree, file);
  Domain d = reader.domain();
  auto errors = std::move(reader.errors());
  if (errors.empty()) errors = checkDomain(d);
  if (!errors.empty()) throw base::InputError(std::move(errors));
  return d;
}

Domain parseDomainFile(const std::string& path) {
  return parseDomain(base::readFile(path), path);
}

Problem parseProblem(std::string_view text, const Domain& domain, std::string_view file) {
  auto tree = detail::readSExpressions(text, file);
  detail::Reader reader(tree, file);
  Problem p = reader.problem();
  auto errors = std::move(reader.errors());
  if (errors.empty()) errors = checkProblem(p, domain);
  if (!errors.empty()) throw base::InputError(std::move(errors));
  return p;
}

Problem parseProblemFile(const std::string& path, const Domain& domain) {
  return parseProblem(base::readFile(path), domain, path);
}

}  // namespace ontoplan::pddl
