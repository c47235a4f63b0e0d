#pragma once
// Registration of the ontoplan subcommands; each lives in its own cmd_*.cpp.
#include <CLI/CLI.hpp>

namespace ontoplan::cli {

void addLoadCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addQueryCommand(CLI::App& app);
void addUpdateCommand(CLI::App& app);
void addServeCommand(CLI::App& app);
void addReasonCommand(CLI::App& app);
void addReplCommand(CLI::App& app);
void addValidateCommand(CLI::App& app);
void addPddlCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addMissionCommand(CLI::App& app);
void addExperimentCommand(CLI::App& app);
void addReplayCommand(CLI::App& app);
void addRulesCommand(CLI::App& app);

/// Thrown by a subcommand to exit with `code` after printing `message` (one line).
struct CommandError {
  std::string message;
  int code = 1;
};

}  // namespace ontoplan::cli
