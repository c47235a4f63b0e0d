#include "ontoplan/kb/diagnostic.hpp"

#include "ontoplan/kb/file_contents.hpp"

namespace ontoplan::kb {

std::string Diagnostic::format() const {
  std::string out = file.empty() ? "<input>" : file;
  if (line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  out += ": ";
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

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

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

}  // namespace ontoplan::kb
