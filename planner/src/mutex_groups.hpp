#pragma once
// "At most one of these is true" invariants found in the ground task, such as a vehicle being
// at or near one waypoint only (internal to planner/).
#include <cstdint>
#include <vector>

#include "ontoplan/planner/task.hpp"

namespace ontoplan::planner::detail {

/// Per fact, the group it belongs to (-1: none). Two different facts with the same group
/// are never true together. A group is a set of predicates sharing their first argument (the
/// owner, as "at ?v -" and "near ?v -"), linked by actions that delete one for an owner and
/// add another; it is kept when every ground action adds, per owner, no more of its facts
/// than it deletes at its start of those its start requires, and the initial state holds at
/// most one per owner.
std::vector<std::int64_t> atMostOneGroups(const Task& task);

}  // namespace ontoplan::planner::detail
