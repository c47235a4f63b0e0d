#pragma once
// What CLI11 reports badly: an unknown subcommand ("a subcommand is required") and an unknown
// option after one (reported as whatever positional argument fails its check first). Checked
// before parsing, so the user reads the real mistake.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace ontoplan::cli {

/// The first usage mistake in argv that CLI11 would misreport, as a message; none when fine.
std::optional<std::string> usageMistake(CLI::App& app, int argc, char** argv);

/// A check for an option holding a count (nodes, MB, triples): digits only. CLI11 reads "-5"
/// into an unsigned option as a wrapped-around huge number (a bound silently lifted), so a
/// sign, a fraction or anything else is refused, naming `what`.
CLI::Validator countOf(const std::string& what);

/// The exit codes every subcommand shares, for its --help; `no` and `limit` say what 2 and 3
/// mean for it (empty: the command never answers no / has no limit).
std::string exitStatusFooter(const std::string& no, const std::string& limit);

}  // namespace ontoplan::cli
