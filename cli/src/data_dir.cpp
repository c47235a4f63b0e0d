#include "data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "commands.hpp"

namespace ontoplan::cli {

namespace {

namespace fs = std::filesystem;

bool holdsData(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "rules" / "auv" / "mission.rules", ec) &&
         fs::is_regular_file(dir / "pddl" / "domains" / "auv_inspection.pddl", ec);
}

std::string checked(const std::string& dir, const std::string& from) {
  if (!holdsData(dir))
    throw CommandError{from + " " + dir +
                       " does not hold ontoplan's data (rules/auv/mission.rules, "
                       "pddl/domains/auv_inspection.pddl)"};
  return dir;
}

}  // namespace

std::string dataDirectory(const std::string& given) {
  if (!given.empty()) return checked(given, "--data-dir");
  if (const char* env = std::getenv("ONTOPLAN_DATA"); env && *env)
    return checked(env, "ONTOPLAN_DATA");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / ONTOPLAN_INSTALL_DATADIR;
    if (holdsData(installed)) return installed.lexically_normal().string();
  }
  if (holdsData(ONTOPLAN_BUILD_DATA_DIR)) return ONTOPLAN_BUILD_DATA_DIR;
  throw CommandError{
      "cannot find ontoplan's data (rules, PDDL domains, scenarios): give --data-dir DIR or set "
      "ONTOPLAN_DATA"};
}

}  // namespace ontoplan::cli
