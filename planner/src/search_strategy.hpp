#pragma once
// What every search strategy of the planner is to the pipeline that composes them (internal to
// planner/).
namespace ontoplan::planner::detail {

/// How a strategy's run ended.
enum class Outcome {
  Found,      // it found a better plan (the incumbent has it)
  Exhausted,  // it has nothing left to try
  Stopped,    // a stop condition holds (the search space says which)
  Paused,     // its slice of nodes is spent; run it again to go on
};

/// One search strategy (hill climbing, lazy best-first search) on the shared search space,
/// offering its plans to the shared incumbent. As Fast Downward's search algorithms are behind
/// step(), ours are behind one call: the pipeline (SearchPipeline) runs a strategy as one of
/// its phases and decides from the outcome what comes next.
class SearchStrategy {
 public:
  virtual ~SearchStrategy() = default;
  virtual Outcome step() = 0;
};

}  // namespace ontoplan::planner::detail
