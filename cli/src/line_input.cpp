#include "line_input.hpp"

#include <editline/readline.h>

#include <cstdlib>
#include <cstring>
#include <istream>

namespace ontoplan::cli {

namespace {

// libedit's completion hooks are plain functions; they reach the completer through these.
LineInput::Completer* gCompleter = nullptr;
std::vector<std::string> gCandidates;

char* nextCandidate(const char*, int state) {
  static std::size_t index = 0;
  if (state == 0) index = 0;
  if (index >= gCandidates.size()) return nullptr;
  return strdup(gCandidates[index++].c_str());
}

char** complete(const char* text, int start, int) {
  if (!gCompleter || !rl_line_buffer) return nullptr;
  gCandidates = (*gCompleter)(rl_line_buffer, static_cast<std::size_t>(start));
  if (gCandidates.empty()) return nullptr;  // file names
  rl_attempted_completion_over = 1;
  return rl_completion_matches(text, nextCandidate);
}

/// The editing terminal of the REPL.
class EditingTerminal : public LineInput {
 public:
  explicit EditingTerminal(Completer completer) : completer_(std::move(completer)) {
    rl_readline_name = "ontoplan";
    gCompleter = &completer_;
    rl_attempted_completion_function = complete;
    using_history();
    if (const char* home = std::getenv("HOME")) {
      history_ = std::string(home) + "/.ontoplan_history";
      read_history(history_.c_str());
    }
  }
  ~EditingTerminal() override {
    if (!history_.empty()) write_history(history_.c_str());
    gCompleter = nullptr;
  }

  std::optional<std::string> read(const char* prompt) override {
    char* line = readline(prompt);
    if (!line) return std::nullopt;
    std::string s(line);
    std::free(line);
    if (!s.empty()) add_history(s.c_str());
    return s;
  }

 private:
  Completer completer_;
  std::string history_;
};

/// Lines of a script.
class StreamInput : public LineInput {
 public:
  explicit StreamInput(std::istream& in) : in_(in) {}
  std::optional<std::string> read(const char*) override {
    std::string s;
    if (!std::getline(in_, s)) return std::nullopt;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }

 private:
  std::istream& in_;
};

}  // namespace

std::unique_ptr<LineInput> editingTerminal(LineInput::Completer completer) {
  return std::make_unique<EditingTerminal>(std::move(completer));
}

std::unique_ptr<LineInput> streamInput(std::istream& in) {
  return std::make_unique<StreamInput>(in);
}

}  // namespace ontoplan::cli
