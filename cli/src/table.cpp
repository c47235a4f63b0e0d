#include "table.hpp"

#include <algorithm>
#include <ostream>

#include "term_format.hpp"

namespace ontoplan::cli {

namespace {
std::size_t displayWidth(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}
}  // namespace

void Table::print(std::ostream& out) const {
  std::vector<std::size_t> width(header_.size());
  for (std::size_t c = 0; c < header_.size(); ++c) width[c] = displayWidth(header_[c]);
  for (const auto& row : rows_)
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c)
      width[c] = std::max(width[c], displayWidth(row[c]));
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t c = 0; c < width.size(); ++c) {
      const std::string& cell = c < cells.size() ? cells[c] : std::string();
      text += cell;
      if (c + 1 < width.size()) text += std::string(width[c] - displayWidth(cell) + 2, ' ');
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out << text << '\n';
  };
  line(header_);
  std::vector<std::string> rule;
  for (auto w : width) rule.push_back(std::string(w, '-'));
  line(rule);
  for (const auto& row : rows_) line(row);
}

Table patternTable(const kb::Store& store, const kb::Query& query, std::size_t limit,
                   std::size_t& delivered) {
  std::vector<std::string> header;
  for (const auto& v : query.variables()) header.push_back("?" + v);
  Table table(header);
  delivered = kb::evaluate(store, query, [&](std::span<const kb::TermId> row) {
    table.addRow(displayRow(store, row));
    return limit == 0 || table.rows() < limit;
  });
  return table;
}

}  // namespace ontoplan::cli
