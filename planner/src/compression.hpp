#pragma once
// Which durative actions the search may end at once after their start (internal to
// planner/).
#include <cstdint>
#include <vector>

#include "ontoplan/planner/task.hpp"

namespace ontoplan::planner::detail {

/// Per action, whether it is compression-safe: applying its end right after its start (the
/// schedule still puts the end a duration later) loses no plan, because no other action can
/// make use of the time between them. POPF's analysis (Coles et al.) in our own terms, and
/// one test more: the end reads nothing but the action's invariants; it changes no fluent;
/// no condition anywhere (nor a negative goal) needs a fact it adds to be false, nor (the
/// test POPF lacks) does a snap other than its own start delete, without needing it, a fact
/// it adds that a condition or goal needs true (the end would come first, the delete
/// after); and each fact
/// it deletes (and does not add again) is needed by no condition or goal and touched by no
/// timed literal, or else is neither a goal nor touched by a timed literal and is held as a
/// lock — an invariant of the action itself, and every action that needs it either holds it
/// over all and deletes it at its end, or takes it at its start (deleting it there).
///
/// POPF's own analysis leaves out the test of another snap deleting what the end adds;
/// CompressionRule::AsPopf does so too. It loses plans (the end comes before the delete
/// where the plan needs it after), but ends more actions at once, which makes the climbs
/// faster: the search climbs so and proves with the full rule (search_pipeline.cpp).
enum class CompressionRule : std::uint8_t { LosesNoPlan, AsPopf };
/// Both sets, from one pass over the ground actions (asPopf holds every action of
/// losesNoPlan, and those only the blind-deleter test refuses).
struct CompressionSafeSets {
  std::vector<char> losesNoPlan, asPopf;
};
CompressionSafeSets compressionSafeSets(const Task& task);
/// The set of one rule.
std::vector<char> compressionSafeActions(const Task& task,
                                         CompressionRule rule = CompressionRule::LosesNoPlan);

}  // namespace ontoplan::planner::detail
