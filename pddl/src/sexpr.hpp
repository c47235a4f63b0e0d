#pragma once
// A PDDL file as a tree of parenthesised lists and atoms (internal to pddl/).
#include <cstdint>
#include <string_view>
#include <vector>

namespace ontoplan::pddl::detail {

/// One node of the tree, stored in preorder: a list's children follow it, up to `end`.
struct SNode {
  enum class Kind : std::uint8_t { List, Symbol, Variable, Keyword, Number };
  Kind kind = Kind::List;
  std::uint32_t offset = 0;  // byte offset of the node in the text
  std::uint32_t end = 0;     // List: index one past its last descendant; atoms: own index + 1
  std::uint32_t length = 0;  // atoms: bytes of the token as written (`?x`, `:types`, `1.5`)
};

/// The top-level lists of a file. Throws base::InputError (unbalanced parentheses, a character
/// that cannot start a token) with file:line:column.
struct SExprFile {
  std::string_view text;
  std::vector<SNode> nodes;
};
SExprFile readSExpressions(std::string_view text, std::string_view file);

}  // namespace ontoplan::pddl::detail
