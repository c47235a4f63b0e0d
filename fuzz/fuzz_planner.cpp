// libFuzzer target: a domain and a problem separated by a line "----"; when both parse and
// check, the planner runs on them with a small node budget. It must not crash, and every plan
// it returns must pass the validator (it counts those that do not as planner bugs).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/check.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/planner.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ontoplan;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto cut = text.find("\n----\n");
  if (cut == std::string_view::npos) return 0;
  try {
    auto d = pddl::parseDomain(text.substr(0, cut), "fuzz-domain.pddl");
    auto p = pddl::parseProblem(text.substr(cut + 6), d, "fuzz-problem.pddl");
    if (!pddl::checkDomain(d).empty() || !pddl::checkProblem(p, d).empty()) return 0;
    planner::PlannerOptions o;
    o.stop.nodeBudget = 2000;
    o.stop.timeLimitSeconds = 2;
    o.stop.memoryLimitMB = 256;
    auto r = planner::plan(d, p, o);
    if (r.stats.invalidPlans > 0) std::abort();  // the planner made an invalid plan
    if (r.plan && !pddl::validate(d, p, *r.plan).valid) std::abort();
  } catch (const base::InputError&) {
  }
  return 0;
}
