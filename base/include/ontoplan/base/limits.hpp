#pragma once
// Process-wide limits that protect the parsers: how deeply brackets may nest in a file
// (PDDL lists, Turtle blank nodes and collections). Deeper input is rejected with its position
// instead of exhausting the stack of the recursive readers.
#include <cstddef>

namespace ontoplan::base {

inline constexpr std::size_t kDefaultMaxNesting = 1000;

/// The deepest nesting the parsers accept (`ontoplan --max-nesting N`).
std::size_t maxNesting();
void setMaxNesting(std::size_t depth);

}  // namespace ontoplan::base
