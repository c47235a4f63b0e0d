#pragma once
// Regular expressions as Jena's regex builtin reads them: Java's syntax, matched against the
// whole text (String.matches). PCRE2 implements that syntax closely: inline flags such as
// (?i), classes, quantifiers, look-around, back references.
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ontoplan::rules {

/// Thrown for a pattern that does not compile: where (in characters from the pattern's start)
/// and why.
class RegexError : public std::runtime_error {
 public:
  RegexError(std::size_t offset, const std::string& message)
      : std::runtime_error(message), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

/// A compiled pattern (UTF-8). Example: JavaRegex("(?i)ann(a?)").matches("ANNA", &groups)
/// is true with groups {"A"}.
class JavaRegex {
 public:
  /// Throws RegexError for an invalid pattern.
  explicit JavaRegex(std::string_view pattern);
  ~JavaRegex();
  JavaRegex(JavaRegex&&) noexcept;
  JavaRegex& operator=(JavaRegex&&) noexcept;

  /// Whether the whole of `text` matches; `groups`, when given, receives groups 1..n (an
  /// unmatched group as "").
  bool matches(std::string_view text, std::vector<std::string>* groups = nullptr) const;
  std::size_t groupCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ontoplan::rules
