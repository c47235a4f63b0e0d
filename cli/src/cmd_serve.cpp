// ontoplan serve --db DB [--rules R...] [--port 3030] [--bind 127.0.0.1] [--allow-update]
//                [--token T] [--timeout S] [--max-request-mb N]
#include "commands.hpp"
#include "reasoning_limits.hpp"
#include "sparql_endpoint.hpp"

namespace ontoplan::cli {

void addServeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "serve",
      "Serve a database over HTTP: the SPARQL 1.1 Protocol at /sparql (queries; updates with "
      "--allow-update) and the Graph Store Protocol for the default graph at /data?default");
  auto o = std::make_shared<EndpointOptions>();
  auto mb = std::make_shared<std::size_t>(16);
  cmd->add_option("--db", o->db, "SQLite database (created if missing)")->required();
  cmd->add_option("--rules", o->rules, "rule file to add to the database's; repeat for more")
      ->check(CLI::ExistingFile)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--port", o->port, "TCP port (0: any free port, printed)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--bind", o->bind, "address to listen on (default 127.0.0.1: this machine only)");
  cmd->add_flag("--allow-update", o->allowUpdate, "accept SPARQL Update and Graph Store writes");
  cmd->add_option("--token", o->token,
                  "with --allow-update: writes need Authorization: Bearer TOKEN");
  cmd->add_option("--timeout", o->timeoutSeconds, "seconds a query may run (default 30)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-request-mb", *mb, "largest request body accepted (default 16)")
      ->check(CLI::Range(1, 4096));
  auto limits = addReasoningLimits(cmd);
  cmd->callback([o, mb, limits] {
    o->maxRequestBytes = *mb << 20;
    o->knowledge.reasoning = *limits;
    int rc = runEndpoint(*o);
    if (rc != 0) throw CommandError{"cannot listen on " + o->bind + ":" + std::to_string(o->port)};
  });
}

}  // namespace ontoplan::cli
