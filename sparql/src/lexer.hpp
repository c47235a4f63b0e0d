#pragma once
// The tokens of SPARQL 1.1 text (internal to sparql/), each with its byte offset.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ontoplan::sparql::detail {

struct Token {
  enum class Kind {
    Iri,      // <...> (text: the IRI, escapes decoded)
    PName,    // prefix:local (text as written, local escapes decoded)
    Blank,    // _:label (text: the label)
    Var,      // ?x or $x (text: x)
    LangTag,  // @en (text: en)
    Integer,  // text as written
    Decimal,
    Double,
    String,  // text: the decoded value
    Name,    // a keyword or function name, or `a` (text as written)
    Nil,     // ( )
    Anon,    // [ ]
    Punct,   // { } ( ) [ ] . , ; * / | ^ ? + - ! = != < > <= >= && || ^^
    End,
  };
  Kind kind = Kind::End;
  std::string text;
  std::size_t offset = 0;
};

/// Splits `text` into tokens; `error` receives the offset and message of the first bad token
/// (the token list then ends there).
std::vector<Token> tokenize(std::string_view text, std::size_t& errorOffset, std::string& error);

}  // namespace ontoplan::sparql::detail
