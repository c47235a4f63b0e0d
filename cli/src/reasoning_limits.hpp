#pragma once
// The options that bound reasoning (--max-derived, --memory) for a command that reasons.
#include <memory>

#include <CLI/CLI.hpp>

#include "ontoplan/reasoner/reasoner.hpp"

namespace ontoplan::cli {

/// Adds --max-derived and --memory to `cmd`; the options they fill, defaults included.
std::shared_ptr<reasoner::ReasonerOptions> addReasoningLimits(CLI::App* cmd);

}  // namespace ontoplan::cli
