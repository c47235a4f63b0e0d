#pragma once
// Where a command's triples come from: a database (--db), or data files (--data) with the
// closure of rule files (--rules) computed in memory.
#include <memory>
#include <string>
#include <vector>

#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/kb/store.hpp"

namespace ontoplan::cli {

/// Fills `store` from the database `db` (kept open in `persisted`), or else loads `data` (one
/// transaction) and adds the closure of `rules`. Throws base::InputError for bad input.
void openStore(kb::Store& store, std::unique_ptr<kb::SqliteStore>& persisted, const std::string& db,
               const std::vector<std::string>& data, const std::vector<std::string>& rules);

}  // namespace ontoplan::cli
