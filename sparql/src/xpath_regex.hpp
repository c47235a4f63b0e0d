#pragma once
// XPath regular expressions as SPARQL's REGEX and REPLACE use them (internal to sparql/):
// a match anywhere in the text, the flags i, s, m, x and q. PCRE2 reads XPath's syntax.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace ontoplan::sparql::detail {

class XPathRegex {
 public:
  /// Empty when the pattern or the flags are invalid.
  static std::optional<XPathRegex> compile(std::string_view pattern, std::string_view flags);
  ~XPathRegex();
  XPathRegex(XPathRegex&&) noexcept;
  XPathRegex& operator=(XPathRegex&&) noexcept;

  bool search(std::string_view text) const;
  /// Every match replaced by `replacement` ($1... name groups); empty when the replacement is
  /// invalid or the pattern matches the empty string (an error in XPath).
  std::optional<std::string> replace(std::string_view text, std::string_view replacement) const;

 private:
  XPathRegex() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ontoplan::sparql::detail
