// Reading `action` lines of a mapping file (see action_role.hpp).
#include "ontoplan/compiler/action_role.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace ontoplan::pddl {

namespace {

struct RoleWord {
  ActionRole::Kind kind;
  const char* word;
  bool needsFromTo, needsAt, needsTarget;
};

constexpr std::array<RoleWord, 5> kRoles = {{
    {ActionRole::Kind::Move, "move", true, false, false},
    {ActionRole::Kind::Correct, "correct", false, true, false},
    {ActionRole::Kind::Inspect, "inspect", false, true, true},
    {ActionRole::Kind::Light, "light", false, true, true},
    {ActionRole::Kind::Observe, "observe", false, true, true},
}};

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The words of `text` with their offsets.
std::vector<std::pair<std::string_view, std::size_t>> wordsOf(std::string_view text) {
  std::vector<std::pair<std::string_view, std::size_t>> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    if (j > i) words.emplace_back(text.substr(i, j - i), i);
    i = j;
  }
  return words;
}

}  // namespace

const char* toString(ActionRole::Kind kind) {
  for (const auto& r : kRoles)
    if (r.kind == kind) return r.word;
  return "?";
}

std::optional<ActionRole> parseActionRole(std::string_view text, const Domain& domain,
                                          const std::string& file, unsigned line,
                                          std::size_t column,
                                          std::vector<base::Diagnostic>& errors) {
  const std::size_t before = errors.size();
  const auto error = [&](std::size_t offset, std::string message) {
    errors.push_back({file, line, static_cast<unsigned>(column + offset + 1), std::move(message)});
  };
  const auto words = wordsOf(text);
  if (words.size() < 2) {
    error(0,
          "expected: action NAME ROLE part=?parameter ... (roles: move, correct, inspect, "
          "light, observe)");
    return std::nullopt;
  }
  ActionRole role;
  role.line = line;
  role.action = lower(words[0].first);
  const auto action = std::find_if(domain.actions.begin(), domain.actions.end(),
                                   [&](const Action& a) { return a.name == role.action; });
  if (action == domain.actions.end()) {
    error(words[0].second, "the domain has no action '" + role.action + "'");
    return std::nullopt;
  }
  const std::string roleWord = lower(words[1].first);
  const auto known = std::find_if(kRoles.begin(), kRoles.end(),
                                  [&](const RoleWord& r) { return roleWord == r.word; });
  if (known == kRoles.end()) {
    error(words[1].second,
          "unknown role '" + roleWord + "' (move, correct, inspect, light, observe)");
    return std::nullopt;
  }
  role.kind = known->kind;
  bool hasVehicle = false;
  std::vector<std::string> seen;
  for (std::size_t w = 2; w < words.size(); ++w) {
    const auto [word, offset] = words[w];
    const auto eq = word.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == word.size()) {
      error(offset, "expected part=?parameter or setting=value, not '" + std::string(word) + "'");
      continue;
    }
    const std::string key = lower(word.substr(0, eq)), value = lower(word.substr(eq + 1));
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      error(offset, "'" + key + "' is given twice");
      continue;
    }
    seen.push_back(key);
    if (key == "ends") {
      if (value == "at")
        role.ends = ActionRole::Ends::At;
      else if (value == "near")
        role.ends = ActionRole::Ends::Near;
      else
        error(offset + eq + 1, "expected ends=at or ends=near");
      continue;
    }
    if (key == "duration") {
      if (value == "executor")
        role.executorEndsIt = true;
      else if (value != "plan")
        error(offset + eq + 1, "expected duration=executor or duration=plan");
      continue;
    }
    std::optional<std::size_t>* part = key == "from"     ? &role.from
                                       : key == "to"     ? &role.to
                                       : key == "at"     ? &role.at
                                       : key == "target" ? &role.target
                                                         : nullptr;
    if (!part && key != "vehicle") {
      error(offset,
            "unknown part '" + key + "' (vehicle, from, to, at, target; settings: ends, duration)");
      continue;
    }
    if (value.front() != '?') {
      error(offset + eq + 1, "expected a parameter of " + role.action + " (?name) for " + key);
      continue;
    }
    const auto& params = action->parameters;
    const auto p = std::find_if(params.begin(), params.end(),
                                [&](const TypedName& t) { return t.name == value.substr(1); });
    if (p == params.end()) {
      error(offset + eq + 1, role.action + " has no parameter " + value);
      continue;
    }
    const auto index = static_cast<std::size_t>(p - params.begin());
    if (part) {
      *part = index;
    } else {
      role.vehicle = index;
      hasVehicle = true;
    }
  }
  if (errors.size() != before) return std::nullopt;  // a part named wrongly is not missing
  const auto need = [&](bool needed, bool given, const char* what) {
    if (needed && !given)
      error(words[1].second, std::string("a ") + known->word + " names its " + what);
  };
  need(true, hasVehicle, "vehicle (vehicle=?parameter)");
  need(known->needsFromTo, role.from && role.to, "from and to waypoints");
  need(known->needsAt, role.at.has_value(), "waypoint (at=?parameter)");
  need(known->needsTarget, role.target.has_value(), "target (target=?parameter)");
  if (errors.size() != before) return std::nullopt;
  return role;
}

}  // namespace ontoplan::pddl
