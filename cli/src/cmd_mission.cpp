// ontoplan mission [SCENARIO] [--no-pillars] [--seed N] [--log FILE] [--kb FILE] [--svg FILE]
//                  [--domain FILE --map FILE]
// ontoplan experiment [--seeds N] [--csv FILE]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>

#include "commands.hpp"
#include "data_dir.hpp"
#include "interrupt.hpp"
#include "ontoplan/sim/mission.hpp"
#include "ontoplan/sim/scenario.hpp"
#include "ontoplan/sim/svg_report.hpp"

namespace ontoplan::cli {
namespace {

sim::Scenario scenarioFrom(const std::string& path) {
  if (path.empty()) return sim::parseScenario(sim::defaultScenarioText(), "<default scenario>");
  return sim::loadScenario(path);
}

void printSummary(const sim::MissionResult& r) {
  std::printf("mission time %.1f s, %zu actions executed, goals %zu/%zu, %zu plans in %.2f s\n",
              r.missionTime, r.actions, r.goalsAchieved, r.goalsTotal, r.plans, r.planningSeconds);
  std::size_t replans = 0;
  std::map<std::string, std::size_t> byName;  // in the order of the names, as the log's replay
  for (const auto& [reason, n] : r.replans) {
    replans += n;
    byName[sim::toString(reason)] += n;
  }
  std::printf("replans: %zu", replans);
  for (const auto& [name, n] : byName) std::printf(", %s %zu", name.c_str(), n);
  std::printf("\n");
  if (!r.stopped.empty()) std::printf("stopped: %s\n", r.stopped.c_str());
  for (const auto& g : r.unachieved) std::printf("unachieved: %s\n", g.c_str());
}

void addPlanningOptions(CLI::App* cmd, std::size_t& nodes, double& seconds) {
  cmd->add_option("--plan-nodes", nodes,
                  "search nodes per planning episode (default 200000; 0: no budget); a budget "
                  "makes a mission the same for a seed on any machine");
  cmd->add_option("--plan-time", seconds, "seconds per planning episode, a safety cap (default 60)")
      ->check(CLI::PositiveNumber);
}

}  // namespace

void addMissionCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "mission", "Run the simulated two-AUV inspection mission (closed loop, with replanning)");
  struct Args {
    std::string scenario, data, log, kb, svg, domain, map;
    bool noPillars = false, quiet = false;
    std::uint64_t seed = 0;
    double planTime = sim::MissionOptions{}.planTimeLimit;
    std::size_t planNodes = sim::MissionOptions{}.planNodes;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("scenario", a->scenario, "scenario file (TOML); default: the built-in one")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-pillars", a->noPillars,
                "without pillar knowledge: inspect every circle point by point");
  auto* seed = cmd->add_option("--seed", a->seed, "random seed (default: the scenario's)");
  cmd->add_option("--log", a->log, "write the mission log to this SQLite file");
  cmd->add_option("--kb", a->kb,
                  "keep the knowledge base in this new SQLite file (one transaction per ping)");
  cmd->add_option("--svg", a->svg, "write a top view and a Gantt chart to this SVG file");
  addPlanningOptions(cmd, a->planNodes, a->planTime);
  cmd->add_option("--data-dir", a->data, "folder with rules/auv and pddl/domains");
  auto* domain = cmd->add_option("--domain", a->domain,
                                 "planning domain (default: pddl/domains/auv_inspection.pddl)")
                     ->check(CLI::ExistingFile);
  cmd->add_option("--map", a->map,
                  "mapping file: knowledge base to problem, and each action's role for the "
                  "executor (default: pddl/domains/auv_inspection.map)")
      ->check(CLI::ExistingFile)
      ->needs(domain);
  domain->needs("--map");
  cmd->add_flag("-q,--quiet", a->quiet, "print the summary only");
  cmd->footer("Exit status: 0 every goal achieved, 2 some goal not achieved, 1 bad input.");
  cmd->callback([a, seed] {
    const sim::Scenario scenario = scenarioFrom(a->scenario);
    sim::MissionOptions options;
    options.pillarKnowledge = !a->noPillars;
    if (seed->count()) options.seed = a->seed;
    options.dataDir = dataDirectory(a->data);
    options.domainFile = a->domain;
    options.mappingFile = a->map;
    options.logPath = a->log;
    options.kbPath = a->kb;
    options.planTimeLimit = a->planTime;
    options.planNodes = a->planNodes;
    // Ctrl-C: the mission ends where it is, its log, knowledge base and report complete.
    options.stopWhen.push_back(whenInterrupted());
    if (!a->quiet) options.progress = [](const std::string& line) { std::puts(line.c_str()); };
    std::printf("scenario '%s': %zu pillars, %zu walls, %s\n", scenario.name.c_str(),
                scenario.pillars.size(), scenario.walls.size(),
                a->noPillars ? "inspection points only" : "with pillar knowledge");
    const auto result = sim::runMission(scenario, options);
    printSummary(result);
    if (!a->svg.empty()) {
      std::ofstream out(a->svg);
      out << sim::svgReport(scenario, options, result);
      if (!out) throw CommandError{"cannot write " + a->svg};
      std::printf("wrote %s\n", a->svg.c_str());
    }
    // A site surveyed without finding anything to inspect is not a failure.
    if (!result.complete && (result.goalsTotal > 0 || !result.unachieved.empty()))
      throw CommandError{"some goals were not achieved", 2};
  });
}

void addExperimentCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "experiment",
      "Reproduce the paper's Table 1: 1, 2 and 3 pillars, with and without pillar "
      "knowledge, over several seeds");
  struct Args {
    std::string csv, data;
    unsigned seeds = 2;
    double planTime = sim::MissionOptions{}.planTimeLimit;
    std::size_t planNodes = sim::MissionOptions{}.planNodes;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--seeds", a->seeds, "seeds per scenario (default 2)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--csv", a->csv, "write one row per run to this file");
  addPlanningOptions(cmd, a->planNodes, a->planTime);
  cmd->add_option("--data-dir", a->data, "folder with rules/auv, pddl/domains and sim/scenarios");
  cmd->callback([a] {
    const std::string dir = dataDirectory(a->data);
    std::ofstream csv;
    if (!a->csv.empty()) {
      csv.open(a->csv);
      if (!csv) throw CommandError{"cannot write " + a->csv};
      csv << "pillars,seed,mode,mission_time_s,actions,goals_total,goals_achieved,replans,"
             "planning_s\n";
    }
    std::printf("%-8s %-5s %-9s %10s %8s %7s %8s\n", "pillars", "seed", "mode", "time (s)",
                "actions", "goals", "replans");
    struct Sums {
      double time = 0, actions = 0;
      int runs = 0;
    } sums[2];
    bool allGoals = true;
    for (int pillars = 1; pillars <= 3; ++pillars)
      for (unsigned seed = 1; seed <= a->seeds; ++seed)
        for (int mode = 0; mode < 2; ++mode) {
          const auto scenario =
              sim::loadScenario(dir + "/sim/scenarios/pillars" + std::to_string(pillars) + ".toml");
          sim::MissionOptions options;
          options.pillarKnowledge = mode == 1;
          options.seed = seed;
          options.dataDir = dir;
          options.planTimeLimit = a->planTime;
          options.planNodes = a->planNodes;
          const auto r = sim::runMission(scenario, options);
          std::size_t replans = 0;
          for (const auto& [reason, n] : r.replans) replans += n;
          const char* name = mode ? "pillars" : "ips-only";
          std::printf("%-8d %-5u %-9s %10.1f %8zu %3zu/%-3zu %8zu\n", pillars, seed, name,
                      r.missionTime, r.actions, r.goalsAchieved, r.goalsTotal, replans);
          std::fflush(stdout);
          if (csv)
            csv << pillars << ',' << seed << ',' << name << ',' << r.missionTime << ',' << r.actions
                << ',' << r.goalsTotal << ',' << r.goalsAchieved << ',' << replans << ','
                << r.planningSeconds << '\n';
          sums[mode].time += r.missionTime;
          sums[mode].actions += static_cast<double>(r.actions);
          ++sums[mode].runs;
          allGoals = allGoals && r.complete;
        }
    const double t0 = sums[0].time / sums[0].runs, t1 = sums[1].time / sums[1].runs;
    const double a0 = sums[0].actions / sums[0].runs, a1 = sums[1].actions / sums[1].runs;
    std::printf("\naverage   ips-only %.1f s, %.1f actions; pillars %.1f s, %.1f actions\n", t0, a0,
                t1, a1);
    std::printf("with pillar knowledge: %.0f%% shorter, %.0f%% fewer actions (paper: 41%%, 60%%)\n",
                100 * (1 - t1 / t0), 100 * (1 - a1 / a0));
    if (!allGoals) throw CommandError{"some run did not achieve every goal", 2};
  });
}

}  // namespace ontoplan::cli
