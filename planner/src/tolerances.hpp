#pragma once
// The planner's numeric tolerances, named once with the reason for each. The one tolerance a
// plan's user sees, the separation between mutex happenings (ε, 0.001 by default), is
// PlannerOptions::separation; these are far below it and only absorb floating-point rounding.

namespace ontoplan::planner::tolerance {

/// Rounding noise: two times, makespans, metric values, goal distances or numeric deficits
/// computed through different sums of the same doubles may differ by this much and are equal.
/// A millionth of the separation, so no real difference of timing is lost in it.
inline constexpr double kRounding = 1e-9;

/// How far a partial plan must beat the incumbent's makespan (or its estimate the bound) to be
/// searched further in the anytime phase. Larger than kRounding so that a plan equal to the
/// incumbent up to rounding (the same steps in another order) is not found again and again.
inline constexpr double kBoundMargin = 1e-6;

/// A numeric effect that brings a condition closer by less than this brings it no closer: the
/// relaxed plan would otherwise count about missing/benefit (unbounded) repetitions of it.
inline constexpr double kNegligibleBenefit = 1e-12;

}  // namespace ontoplan::planner::tolerance
