#pragma once
// Membership in the short, unsorted id lists the task keeps (a snap's adds, an action's
// conditions, a step's reads): a linear scan, which beats any index at their sizes.
#include <algorithm>
#include <vector>

namespace ontoplan::planner::detail {

/// Whether x is an element of v.
template <typename T>
bool contains(const std::vector<T>& v, const T& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

/// Appends x to v unless v holds it already.
template <typename T>
void addUnique(std::vector<T>& v, const T& x) {
  if (!contains(v, x)) v.push_back(x);
}

}  // namespace ontoplan::planner::detail
