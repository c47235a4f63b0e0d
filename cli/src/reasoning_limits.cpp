#include "reasoning_limits.hpp"

namespace ontoplan::cli {

std::shared_ptr<reasoner::ReasonerOptions> addReasoningLimits(CLI::App* cmd) {
  auto options = std::make_shared<reasoner::ReasonerOptions>();
  cmd->add_option("--max-derived", options->maxDerived,
                  "stop reasoning past this many derived triples (nothing is changed)")
      ->capture_default_str();
  cmd->add_option("--memory", options->memoryLimitMB,
                  "stop reasoning once the process holds this many MB (default: half the "
                  "machine's memory; nothing is changed)");
  return options;
}

}  // namespace ontoplan::cli
