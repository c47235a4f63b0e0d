#pragma once
// What a domain's action is to the mission executor, declared in the mapping file.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/ast.hpp"

namespace ontoplan::pddl {

/// The part an action plays for an executor, and which of its parameters is which, declared
/// by a mapping line `action NAME ROLE part=?param ... setting=word ...`:
/// ```
///   action do_hover_fast move vehicle=?v from=?from to=?to ends=near
///   action illuminate_pillar light vehicle=?v at=?wp target=?p duration=executor
/// ```
/// Roles: `move` (from, to: the vehicle travels the roadmap edge), `correct` (at: it regains
/// the waypoint precisely), `inspect` (at, target: it observes an inspection point from the
/// waypoint), `light` (at, target: it lights a target for others) and `observe` (at, target:
/// it observes the target under another vehicle's light). Every role names its `vehicle`.
/// Settings: `ends=at|near` says where the vehicle is when the action has succeeded (at or
/// near `to` for a move, the `at` waypoint otherwise; without it, where it was);
/// `duration=executor` says the executor, not the plan, ends the action (a light lasts as long
/// as what it lights).
struct ActionRole {
  enum class Kind { Move, Correct, Inspect, Light, Observe };
  enum class Ends { Unchanged, At, Near };
  std::string action;
  Kind kind = Kind::Move;
  /// Parameter positions (0-based) of the parts the role has.
  std::size_t vehicle = 0;
  std::optional<std::size_t> from, to, at, target;
  Ends ends = Ends::Unchanged;
  bool executorEndsIt = false;
  unsigned line = 0;

  bool moves() const { return kind == Kind::Move || kind == Kind::Correct; }
  /// The argument of `part` in a ground action's arguments (empty when the role has no such
  /// part or the arguments are too few).
  static std::string argument(const std::vector<std::string>& args,
                              std::optional<std::size_t> part) {
    return part && *part < args.size() ? args[*part] : std::string();
  }
};

/// The role words as the mapping file writes them.
const char* toString(ActionRole::Kind kind);

/// Reads the text after `action` on a mapping line (`NAME ROLE part=?param ...`), checked
/// against the domain's action and its parameters. Errors are appended to `errors` at
/// `line` and the column of the word at fault (`column` is where `text` starts).
std::optional<ActionRole> parseActionRole(std::string_view text, const Domain& domain,
                                          const std::string& file, unsigned line,
                                          std::size_t column,
                                          std::vector<base::Diagnostic>& errors);

}  // namespace ontoplan::pddl
