// Conformance of the plan validator with VAL (KCL-Planning/VAL, `Validate -t 0.001`) on the
// shared corpus of ../shared/benchmarks/val-verdicts: 1,108 plans by POPF, POPF2 and OPTIC on
// IPC and PANDORA problems, and mutated variants of them, each with VAL's verdict. Skipped
// when ../shared is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "shared_benchmarks.hpp"

using namespace ontoplan;
using namespace ontoplan::pddl;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string domain, problem, plan;
  bool valid = false;
};

// cases.csv: domain,problem,plan,val,reason (no field holds a comma but the last).
std::vector<Case> readCases(const fs::path& csv) {
  std::vector<Case> cases;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream row(line);
    Case c;
    std::string verdict;
    std::getline(row, c.domain, ',');
    std::getline(row, c.problem, ',');
    std::getline(row, c.plan, ',');
    std::getline(row, verdict, ',');
    c.valid = verdict == "valid";
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace

TEST(ValConformance, AgreesWithValOnTheSharedCorpus) {
  const fs::path root = test_support::sharedBenchmarks() / "val-verdicts";
  if (!fs::exists(root / "cases.csv")) GTEST_SKIP() << "no " << root.string();
  std::map<std::string, Domain> domains;
  std::map<std::string, Problem> problems;
  std::size_t agree = 0, total = 0;
  std::vector<std::string> disagreements;
  for (const auto& c : readCases(root / "cases.csv")) {
    ++total;
    auto d = domains.find(c.domain);
    if (d == domains.end())
      d = domains.emplace(c.domain, parseDomainFile((root / c.domain).string())).first;
    auto p = problems.find(c.problem);
    if (p == problems.end())
      p = problems.emplace(c.problem, parseProblemFile((root / c.problem).string(), d->second))
              .first;
    bool valid = false;
    std::string why;
    try {
      auto r = validate(d->second, p->second, parsePlanFile((root / c.plan).string()),
                        {.tolerance = 0.001});
      valid = r.valid;
      why = r.error;
    } catch (const base::InputError& e) {
      why = e.what();
    }
    if (valid == c.valid) {
      ++agree;
    } else {
      disagreements.push_back(c.plan + ": VAL " + (c.valid ? "valid" : "invalid") + ", ontoplan " +
                              (valid ? "valid" : "invalid: " + why));
    }
  }
  std::printf("VAL conformance: %zu of %zu plans agree\n", agree, total);
  for (const auto& d : disagreements) std::printf("  %s\n", d.c_str());
  EXPECT_EQ(agree, total);
}
