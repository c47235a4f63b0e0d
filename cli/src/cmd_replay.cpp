// ontoplan replay LOG [--kind K]... : a mission's log, event by event, then a summary.
#include <cstdio>
#include <map>
#include <set>

#include "commands.hpp"
#include "ontoplan/sim/mission_log.hpp"

namespace ontoplan::cli {

void addReplayCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "replay", "Replay a mission log (ontoplan mission --log): its events in order, a summary");
  struct Args {
    std::string log;
    std::vector<std::string> kinds;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("log", a->log, "the mission log (SQLite)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--kind", a->kinds, "show only events of this kind; repeat for more")
      ->check(CLI::IsMember(sim::missionEventKinds()));
  cmd->callback([a] {
    const auto events = sim::readMissionLog(a->log);
    const std::set<std::string> kinds(a->kinds.begin(), a->kinds.end());
    std::map<std::string, std::size_t> byKind, replans;
    for (const auto& e : events) {
      ++byKind[e.kind];
      // Grouped by the reason's name (in that order, as `ontoplan mission` prints them).
      if (e.kind == "replan") ++replans[e.replanReason ? sim::toString(*e.replanReason) : "other"];
      if (!kinds.empty() && !kinds.count(e.kind)) continue;
      std::printf("[%8.1f s] %-16s %-6s %s\n", e.time, e.kind.c_str(), e.vehicle.c_str(),
                  e.detail.c_str());
    }
    std::printf("%zu events:", events.size());
    for (const auto& [kind, n] : byKind) std::printf(" %s %zu,", kind.c_str(), n);
    std::printf("\nreplans by reason:");
    for (const auto& [reason, n] : replans) std::printf(" %s %zu,", reason.c_str(), n);
    std::printf("%s\n", replans.empty() ? " none" : "");
    if (events.empty() || events.back().kind != "end")
      std::printf("the log ends before the mission did (no 'end' event)\n");
  });
}

}  // namespace ontoplan::cli
