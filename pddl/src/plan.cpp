#include "ontoplan/pddl/plan.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

#include "ontoplan/base/diagnostic.hpp"

namespace ontoplan::pddl {

namespace {

/// Reads one plan line; throws a Diagnostic at the offending column.
class LineReader {
 public:
  LineReader(std::string_view line, std::string_view file, unsigned number)
      : s_(line), file_(file), line_(number) {}

  PlanStep read() {
    PlanStep st;
    st.line = line_;
    st.time = number("a start time");
    skip();
    if (!eat(':')) fail("expected ':' after the start time");
    skip();
    if (!eat('(')) fail("expected '(' to open the action");
    skip();
    st.action = word("the action's name");
    while (true) {
      skip();
      if (eat(')')) break;
      if (at >= s_.size()) fail("expected ')' to close the action");
      st.args.push_back(word("an argument"));
    }
    skip();
    if (eat('[')) {
      skip();
      st.duration = number("a duration");
      skip();
      if (!eat(']')) fail("expected ']' after the duration");
    }
    skip();
    if (at < s_.size()) fail("unexpected text after the step");
    if (st.time < 0) fail("a step cannot start before time 0");
    if (st.duration && *st.duration < 0) fail("a duration cannot be negative");
    return st;
  }

 private:
  [[noreturn]] void fail(std::string msg) const {
    throw base::Diagnostic{std::string(file_), line_, base::columnOf(s_, at), std::move(msg)};
  }
  void skip() {
    while (at < s_.size() && (s_[at] == ' ' || s_[at] == '\t' || s_[at] == '\r')) ++at;
  }
  bool eat(char c) {
    if (at < s_.size() && s_[at] == c) {
      ++at;
      return true;
    }
    return false;
  }
  double number(const char* what) {
    skip();
    double v = 0;
    auto r = std::from_chars(s_.data() + at, s_.data() + s_.size(), v);
    if (r.ptr == s_.data() + at) fail(std::string("expected ") + what);
    // from_chars also reads inf, infinity and nan: no time or duration (VAL would loop).
    if (r.ec == std::errc::result_out_of_range) fail(std::string(what) + " too large for a double");
    if (!std::isfinite(v))
      fail(std::string(what) + " must be a finite number, not '" +
           std::string(s_.substr(at, static_cast<std::size_t>(r.ptr - s_.data()) - at)) + "'");
    at = static_cast<std::size_t>(r.ptr - s_.data());
    return v;
  }
  std::string word(const char* what) {
    std::size_t start = at;
    while (at < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at])) || s_[at] == '_' ||
                              s_[at] == '-' || s_[at] == '.'))
      ++at;
    if (at == start) fail(std::string("expected ") + what);
    std::string w(s_.substr(start, at - start));
    for (auto& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return w;
  }

  std::string_view s_;
  std::string_view file_;
  unsigned line_;
  std::size_t at = 0;
};

// Reads lines [begin, end) as plan steps, numbered as in the whole text.
Plan parseLines(const std::vector<std::string_view>& lines, std::size_t begin, std::size_t end,
                std::string_view file) {
  Plan plan;
  std::vector<base::Diagnostic> errors;
  for (std::size_t i = begin; i < end; ++i) {
    std::string_view line = lines[i];
    auto semi = line.find(';');
    if (semi != std::string_view::npos) line = line.substr(0, semi);
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    try {
      plan.steps.push_back(LineReader(line, file, static_cast<unsigned>(i + 1)).read());
    } catch (const base::Diagnostic& d) {
      errors.push_back(d);
    }
  }
  if (!errors.empty()) throw base::InputError(std::move(errors));
  return plan;
}

}  // namespace

Plan parsePlan(std::string_view text, std::string_view file) {
  auto lines = base::splitLines(text);
  return parseLines(lines, 0, lines.size(), file);
}

Plan parsePlanFile(const std::string& path) {
  return parsePlan(base::readFile(path), path);
}

namespace {

bool looksLikeStep(std::string_view line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos ||
      !(std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.'))
    return false;
  while (i < line.size() && (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.'))
    ++i;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  return i < line.size() && line[i] == ':';
}

}  // namespace

namespace {

// A line that announces a plan in a planner's log: ontoplan's "; plan: makespan ...", POPF's and
// OPTIC's "; Plan found with metric ...", or a bare "Plan found".
bool announcesPlan(std::string_view line) {
  const auto first = line.find_first_not_of(" \t;");
  if (first == std::string_view::npos) return false;
  line.remove_prefix(first);
  return line.starts_with("plan:") || line.starts_with("Plan found") ||
         line.starts_with("plan found");
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> planBlocksInLog(std::string_view log) {
  auto lines = base::splitLines(log);
  // A block: step lines, with comments and blank lines between them; a line that announces a
  // plan, or any other text, ends it.
  std::vector<std::pair<std::size_t, std::size_t>> blocks;
  bool open = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (looksLikeStep(lines[i])) {
      if (!open) blocks.emplace_back(i, i + 1);
      blocks.back().second = i + 1;
      open = true;
      continue;
    }
    const std::size_t first = lines[i].find_first_not_of(" \t\r");
    const bool filler = first == std::string_view::npos || lines[i][first] == ';';
    if (!filler || announcesPlan(lines[i])) open = false;
  }
  return blocks;
}

Plan parsePlanInLog(std::string_view log, std::string_view file, std::size_t n) {
  const auto blocks = planBlocksInLog(log);
  if (blocks.empty()) throw base::InputError({{std::string(file), 1, 1, "the log holds no plan"}});
  if (n > blocks.size())
    throw base::InputError({{std::string(file), 0, 0,
                             "the log holds " + std::to_string(blocks.size()) + " plan" +
                                 (blocks.size() == 1 ? "" : "s") + ", not " + std::to_string(n)}});
  const auto [begin, end] = blocks[n == 0 ? blocks.size() - 1 : n - 1];
  return parseLines(base::splitLines(log), begin, end, file);
}

Plan parseLastPlanInLog(std::string_view log, std::string_view file) {
  return parsePlanInLog(log, file, 0);
}

std::string formatTime(double t) {
  if (t == 0) t = 0;  // -0 (an oracle's or a computation's) is written 0.000
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  if (std::strtod(buf, nullptr) == t) return buf;
  auto r = std::to_chars(buf, buf + sizeof buf, t, std::chars_format::fixed);
  return std::string(buf, r.ptr);
}

std::string writePlan(const Plan& plan) {
  std::string out;
  for (const auto& s : plan.steps) {
    out += formatTime(s.time) + ": (" + s.action;
    for (const auto& a : s.args) out += " " + a;
    out += ")";
    if (s.duration) out += " [" + formatTime(*s.duration) + "]";
    out += '\n';
  }
  return out;
}

}  // namespace ontoplan::pddl
