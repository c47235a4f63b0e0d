#pragma once
// Aligned text tables for query results.
#include <iosfwd>
#include <string>
#include <vector>

#include "ontoplan/kb/query.hpp"

namespace ontoplan::cli {

/// A table printed with columns padded to their widest cell (counted in UTF-8 characters).
class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void addRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  std::size_t rows() const { return rows_.size(); }
  void print(std::ostream& out) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// The solutions of a pattern query as a table with a ?column per variable, at most `limit`
/// rows (0: all); `delivered` is set to the number of solutions read.
Table patternTable(const kb::Store& store, const kb::Query& query, std::size_t limit,
                   std::size_t& delivered);

}  // namespace ontoplan::cli
