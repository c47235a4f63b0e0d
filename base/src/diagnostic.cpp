#include "ontoplan/base/diagnostic.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "ontoplan/base/file_contents.hpp"

namespace ontoplan::base {

std::string Diagnostic::format() const {
  const bool warns = severity == Severity::Warning;
  std::string out;
  if (!warns || !file.empty() || line > 0) {
    out = file.empty() ? "<input>" : file;
    if (line > 0) {
      out += ':' + std::to_string(line);
      if (column > 0) out += ':' + std::to_string(column);
    }
    out += ": ";
  }
  if (warns) out += "warning: ";
  out += message;
  return out;
}

namespace {
std::string joinDiagnostics(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) {
    if (!out.empty()) out += '\n';
    out += d.format();
  }
  return out;
}
}  // namespace

namespace {
// An input with a million errors is reported by its first ones: the rest are counted.
std::vector<Diagnostic> capped(std::vector<Diagnostic> ds) {
  if (ds.size() <= InputError::kMaxShown) return ds;
  Diagnostic more{ds[InputError::kMaxShown].file, 0, 0,
                  "and " + std::to_string(ds.size() - InputError::kMaxShown) + " more errors"};
  ds.resize(InputError::kMaxShown);
  ds.push_back(std::move(more));
  return ds;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(""), diagnostics_(capped(std::move(diagnostics))) {
  static_cast<std::runtime_error&>(*this) = std::runtime_error(joinDiagnostics(diagnostics_));
}

std::string readFile(const std::string& path) {
  return std::string(FileContents(path).view());
}

unsigned columnOf(std::string_view line, std::size_t offset) {
  unsigned col = 1;
  for (std::size_t i = 0; i < offset && i < line.size(); ++i)
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++col;
  return col;
}

Diagnostic diagnosticAt(std::string_view file, std::string_view text, std::size_t offset,
                        std::string message) {
  if (offset > text.size()) offset = text.size();
  unsigned line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return {std::string(file), line, columnOf(text.substr(lineStart), offset - lineStart),
          std::move(message)};
}

}  // namespace ontoplan::base

namespace ontoplan::base {

std::string quotedCharAt(std::string_view text, std::size_t at) {
  auto c = static_cast<unsigned char>(text[at]);
  std::size_t len = c < 0x80 ? 1 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 0;
  bool printable = c >= 0x20 && c != 0x7F;
  if (len > 0 && printable && at + len <= text.size() &&
      firstInvalidUtf8(text.substr(at, len)) == std::string_view::npos)
    return "'" + std::string(text.substr(at, len)) + "'";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02X", c);
  return buf;
}

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t from = 0;
  while (true) {
    auto nl = text.find('\n', from);
    if (nl == std::string_view::npos) {
      lines.push_back(text.substr(from));
      return lines;
    }
    lines.push_back(text.substr(from, nl - from));
    from = nl + 1;
  }
}

std::size_t firstInvalidUtf8(std::string_view text) {
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  std::size_t n = text.size(), i = 0;
  while (i < n) {
    // Eight ASCII bytes at a time: the common case.
    if (i + 8 <= n) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      if ((w & 0x8080808080808080ull) == 0) {
        i += 8;
        continue;
      }
    }
    unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 0;
    if (len == 0 || c > 0xF4 || c == 0xC0 || c == 0xC1 || i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k)
      if ((p[i + k] & 0xC0) != 0x80) return i;
    unsigned char d = p[i + 1];
    if ((c == 0xE0 && d < 0xA0) || (c == 0xED && d >= 0xA0) || (c == 0xF0 && d < 0x90) ||
        (c == 0xF4 && d >= 0x90))
      return i;  // overlong, surrogate, or beyond U+10FFFF
    i += len;
  }
  return std::string_view::npos;
}

}  // namespace ontoplan::base
