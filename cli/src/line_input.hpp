#pragma once
// Where the REPL's lines come from: an editing terminal, or a script on a stream.
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ontoplan::cli {

/// A source of input lines; empty at the end of input.
class LineInput {
 public:
  /// Candidate completions of the word starting at byte `wordStart` of `line`.
  using Completer =
      std::function<std::vector<std::string>(std::string_view line, std::size_t wordStart)>;
  virtual ~LineInput() = default;
  virtual std::optional<std::string> read(const char* prompt) = 0;
};

/// A terminal with line editing, history (kept in ~/.ontoplan_history) and tab completion, by
/// libedit. Falls back to file-name completion for words the completer leaves alone.
std::unique_ptr<LineInput> editingTerminal(LineInput::Completer completer);

/// Lines of a stream, without prompts (scripts and tests).
std::unique_ptr<LineInput> streamInput(std::istream& in);

}  // namespace ontoplan::cli
