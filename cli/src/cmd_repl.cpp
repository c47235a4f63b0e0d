// ontoplan repl [--db DB] [--rules FILE...]
#include <unistd.h>

#include <iostream>

#include "commands.hpp"
#include "line_input.hpp"
#include "repl_session.hpp"

namespace ontoplan::cli {

void addReplCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "repl", "Explore and edit a knowledge base interactively (or run a script given on stdin)");
  auto db = std::make_shared<std::string>();
  auto rulesFiles = std::make_shared<std::vector<std::string>>();
  auto dataFiles = std::make_shared<std::vector<std::string>>();
  auto limit = std::make_shared<std::size_t>(reasoner::ReasonerOptions{}.maxDerived);
  cmd->add_option("--db", *db, "SQLite database to open (created if missing); changes persist");
  cmd->add_option("--rules", *rulesFiles, "rule file to load first; repeat for more")
      ->check(CLI::ExistingFile);
  cmd->add_option("--data", *dataFiles, "data file to load first; repeat for more")
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-derived", *limit, "stop reasoning with an error past this many triples");
  cmd->footer(
      "Type help in the session for its commands. Reading from a pipe or a file, no prompt is "
      "shown; the exit status is 1 if any command failed.");
  cmd->callback([=] {
    ReplSession session(std::cout, std::cerr, *limit);
    if (!db->empty()) session.openDatabase(*db);
    bool ok = true;
    for (const auto& f : *rulesFiles) ok = session.execute("load " + f) && ok;
    for (const auto& f : *dataFiles) ok = session.execute("load " + f) && ok;
    if (session.errors() > 0) throw CommandError{"could not load the files given"};
    bool terminal = isatty(STDIN_FILENO) != 0;
    auto input = terminal ? editingTerminal([&session](std::string_view line, std::size_t start) {
      return session.completions(line, start);
    })
                          : streamInput(std::cin);
    if (terminal) std::cout << "ontoplan repl: type help for the commands, quit to leave\n";
    std::string pending;
    while (auto line = input->read(pending.empty() ? "ontoplan> " : "    ...> ")) {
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
