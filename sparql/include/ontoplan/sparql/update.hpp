#pragma once
// SPARQL 1.1 Update on the store's one default graph: reading a request and applying it.
#include <string>
#include <string_view>
#include <vector>

#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/store.hpp"
#include "ontoplan/sparql/ast.hpp"

namespace ontoplan::sparql {

/// One operation of an update request.
struct UpdateOperation {
  enum class Kind {
    InsertData,  // insert: ground triples
    DeleteData,  // remove: ground triples
    Modify,      // DELETE {remove} INSERT {insert} WHERE {where}; DELETE WHERE {remove} too
    Load,        // iri
    Clear,       // target
    Create,      // target: a named graph
    Transfer,    // ADD / MOVE / COPY from `target` to `destination`
  };
  Kind kind = Kind::InsertData;
  std::vector<TriplePattern> remove, insert;
  Pattern where;
  std::string iri;          // LOAD's source
  std::string target;       // "DEFAULT", "NAMED", "ALL" or a graph IRI
  std::string destination;  // ADD/MOVE/COPY
  std::string verb;         // as written: "CLEAR", "DROP", "ADD"...
  bool silent = false;
  std::string unsupported;  // set when the operation needs named graphs: refused when run
};

/// An update request: operations run in order, each seeing what the previous ones did.
struct UpdateRequest {
  std::vector<std::string> variables;  // every variable by index, as Query::variables
  std::vector<UpdateOperation> operations;
  std::string base;
};

/// Parses SPARQL 1.1 Update text. Throws base::InputError at source:line:column (variables in
/// INSERT DATA or DELETE DATA, blank nodes in a DELETE, bad syntax...). GRAPH, WITH, USING and
/// named-graph targets are read and refused when the request runs.
UpdateRequest parseUpdate(std::string_view text, const kb::PrefixMap& prefixes,
                          std::string_view source = "<update>", std::string base = {});

/// Whether `text` starts (after PREFIX/BASE declarations) with an update operation.
bool looksLikeUpdate(std::string_view text);

/// What one request changed in the asserted graph.
struct UpdateStats {
  std::size_t inserted = 0, deleted = 0;
};

/// Applies `request` to the store's asserted graph, one commit per operation (run it inside
/// knowledge::KnowledgeBase::change to make the request one transaction with the closure
/// maintained). DELETE removes asserted triples: a derived triple stays while what it follows
/// from holds. LOAD reads a file: IRI (or a path). Throws std::runtime_error for what needs
/// named graphs or a network, unless SILENT.
UpdateStats applyUpdate(kb::Store& store, const UpdateRequest& request);

}  // namespace ontoplan::sparql
