#include "reasoning_limits.hpp"

#include "usage_check.hpp"

namespace ontoplan::cli {

std::shared_ptr<reasoner::ReasonerOptions> addReasoningLimits(CLI::App* cmd) {
  auto options = std::make_shared<reasoner::ReasonerOptions>();
  cmd->add_option("--max-derived", options->maxDerived,
                  "stop reasoning past this many derived triples (nothing is changed)")
      ->capture_default_str()
      ->check(countOf("triples"));
  cmd->add_option("--memory", options->memoryLimitMB,
                  "stop reasoning once the process holds this many MB (default: half the "
                  "machine's memory; nothing is changed)")
      ->check(countOf("MB"));
  return options;
}

}  // namespace ontoplan::cli
