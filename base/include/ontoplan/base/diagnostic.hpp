#pragma once
// Errors in user input, with the position where they were found.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ontoplan::base {

/// Where something was written: file, 1-based line and column (columns count characters).
struct SourcePos {
  std::string file;
  unsigned line = 0;
  unsigned column = 0;
};

/// How bad a diagnostic is: an error rejects the input; a warning says what was done with
/// something the input could have meant otherwise, and the work goes on.
enum class Severity { Error, Warning };

/// One problem in an input file. Lines and columns count from 1 (0: not known); columns count
/// characters. Formats as compilers do: "file:line:column: message" for an error,
/// "file:line:column: warning: message" for a warning (a warning with no file, "warning:
/// message").
struct Diagnostic {
  std::string file;
  unsigned line = 0;
  unsigned column = 0;
  std::string message;
  Severity severity = Severity::Error;
  std::string format() const;
};

/// A warning at a place in a file (line and column 0 when not known).
inline Diagnostic warningAt(std::string file, unsigned line, unsigned column, std::string message) {
  return {std::move(file), line, column, std::move(message), Severity::Warning};
}
/// A warning about no one place.
inline Diagnostic warning(std::string message) {
  return warningAt("", 0, 0, std::move(message));
}

/// Thrown when input is rejected; carries the diagnostics that were found (the first
/// kMaxShown of them, and a last one that counts the rest).
class InputError : public std::runtime_error {
 public:
  static constexpr std::size_t kMaxShown = 100;
  explicit InputError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Reads a whole file; throws InputError (with the file name) when it cannot be read.
std::string readFile(const std::string& path);

/// The 1-based column of byte `offset` within `line`, counting UTF-8 characters.
unsigned columnOf(std::string_view line, std::size_t offset);

/// The character at byte `at` of `text` as a message shows it: 'x' in quotes (a whole UTF-8
/// sequence when it is one), or "byte 0x8F" for a control byte or an ill-formed sequence.
std::string quotedCharAt(std::string_view text, std::size_t at);

/// The lines of `text` without their '\n' (line k + 1 is element k); a final line without a
/// newline counts, so "a\nb" and "a\nb\n" have 2 and 3 lines.
std::vector<std::string_view> splitLines(std::string_view text);

/// The byte offset of the first ill-formed UTF-8 sequence in `text` (truncated, overlong,
/// surrogate, beyond U+10FFFF, stray continuation byte), or npos when all of it is valid.
std::size_t firstInvalidUtf8(std::string_view text);

/// A diagnostic placed at byte `offset` of `text` (line and column computed).
Diagnostic diagnosticAt(std::string_view file, std::string_view text, std::size_t offset,
                        std::string message);

}  // namespace ontoplan::base
