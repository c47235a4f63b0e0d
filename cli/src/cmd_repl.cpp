// ontoplan repl [--db DB] [--rules FILE...]
#include <unistd.h>

#include <atomic>
#include <iostream>

#include "commands.hpp"
#include "interrupt.hpp"
#include "line_input.hpp"
#include "reasoning_limits.hpp"
#include "repl_session.hpp"

namespace ontoplan::cli {

void addReplCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "repl", "Explore and edit a knowledge base interactively (or run a script given on stdin)");
  auto db = std::make_shared<std::string>();
  auto rulesFiles = std::make_shared<std::vector<std::string>>();
  auto dataFiles = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--db", *db, "SQLite database to open (created if missing); changes persist");
  cmd->add_option("--rules", *rulesFiles, "rule file to load first; repeat for more")
      ->check(CLI::ExistingFile);
  cmd->add_option("--data", *dataFiles, "data file to load first; repeat for more")
      ->check(CLI::ExistingFile);
  auto limits = addReasoningLimits(cmd);
  cmd->footer(
      "Type help in the session for its commands. Each command is all or nothing; on a terminal, "
      "Ctrl-C interrupts the running command (rolled back) and the session goes on. Reading from "
      "a pipe or a file, no prompt is shown; the exit status is 1 if any command failed.");
  cmd->callback([=] {
    const bool terminal = isatty(STDIN_FILENO) != 0;
    // On a terminal, Ctrl-C interrupts the running command (rolled back), not the session.
    std::atomic<bool>& interrupt = interruptFlag();
    if (terminal) catchInterrupts(true);
    reasoner::ReasonerOptions reasoning = *limits;
    reasoning.interrupt = &interrupt;
    ReplSession session(std::cout, std::cerr, {.reasoning = reasoning});
    if (!db->empty()) session.openDatabase(*db);
    bool ok = true;
    for (const auto& f : *rulesFiles) ok = session.execute("load " + f) && ok;
    for (const auto& f : *dataFiles) ok = session.execute("load " + f) && ok;
    if (session.errors() > 0) throw CommandError{"could not load the files given"};
    auto input = terminal ? editingTerminal([&session](std::string_view line, std::size_t start) {
      return session.completions(line, start);
    })
                          : streamInput(std::cin);
    if (terminal) std::cout << "ontoplan repl: type help for the commands, quit to leave\n";
    std::string pending;
    while (true) {
      interrupt.store(false);
      auto line = input->read(pending.empty() ? "ontoplan> " : "    ...> ");
      if (!line && interrupt.load()) {  // Ctrl-C at the prompt: drop the line, go on
        std::cout << '\n';
        pending.clear();
        continue;
      }
      if (!line) break;
      pending += *line;
      pending += '\n';
      if (ReplSession::needsMore(pending)) continue;
      std::string command = std::move(pending);
      pending.clear();
      if (!session.execute(command)) break;
      std::cout.flush();
    }
    if (!pending.empty()) session.execute(pending);  // the input ended inside a command
    if (!terminal && session.errors() > 0)
      throw CommandError{std::to_string(session.errors()) + " command(s) failed"};
  });
}

}  // namespace ontoplan::cli
