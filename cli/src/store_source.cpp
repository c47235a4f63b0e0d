#include "store_source.hpp"

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "rule_files.hpp"

namespace ontoplan::cli {

void openStore(kb::Store& store, std::unique_ptr<kb::SqliteStore>& persisted, const std::string& db,
               const std::vector<std::string>& data, const std::vector<std::string>& rules) {
  if (!db.empty()) {
    persisted = std::make_unique<kb::SqliteStore>(db, store);
  } else {
    kb::RdfLoader loader(store);
    for (const auto& f : data) loader.addFile(f);
    loader.commit();
  }
  if (!rules.empty()) reasoner::Reasoner(store, loadRuleFiles(rules)).materialize();
}

}  // namespace ontoplan::cli
