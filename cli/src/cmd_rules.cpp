// ontoplan rules --db DB [--load R.rules...] [--clear]
#include <iostream>

#include "commands.hpp"
#include "ontoplan/knowledge/knowledge_base.hpp"
#include "reasoning_limits.hpp"
#include "table.hpp"

namespace ontoplan::cli {

void addRulesCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "rules", "List the rule files a database keeps with its closure, add some, or clear them");
  auto db = std::make_shared<std::string>();
  auto load = std::make_shared<std::vector<std::string>>();
  auto clear = std::make_shared<bool>(false);
  cmd->add_option("--db", *db, "SQLite database")->required()->check(CLI::ExistingFile);
  cmd->add_option("--load", *load, "rule file to add (its closure is derived at once)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--clear", *clear, "take every rule away, and what they derived");
  auto limits = addReasoningLimits(cmd);
  cmd->footer(
      "Every command that changes the database (load, repl, rules) keeps the derived triples the "
      "closure of these rules. Exit status: 0 ok, 1 bad input, 3 a limit stopped reasoning (the "
      "database is unchanged).");
  cmd->callback([=] {
    knowledge::KnowledgeBase base(*db, {.reasoning = *limits});
    if (*clear) base.clearRules();
    for (const auto& f : *load) base.addRuleFile(f);
    Table table({"file", "rules", "kind"});
    for (const auto& f : base.ruleFiles()) {
      std::size_t n = 0;
      for (const auto& r : base.rules().rules) n += r.pos.file == f.name ? 1 : 0;
      table.addRow({f.name, std::to_string(n), f.included ? "included" : "loaded"});
    }
    table.print(std::cout);
    std::cout << base.rules().rules.size() << " rules; "
              << base.store().graph(kb::Graph::Derived).size() << " derived triples at revision "
              << base.store().revision() << '\n';
  });
}

}  // namespace ontoplan::cli
