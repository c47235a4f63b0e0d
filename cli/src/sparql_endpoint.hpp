#pragma once
// The SPARQL endpoint `ontoplan serve` runs: the SPARQL 1.1 Protocol (query by GET and POST,
// update by POST) and the Graph Store Protocol for the default graph, over one knowledge base.
#include <cstddef>
#include <string>
#include <vector>

#include "ontoplan/knowledge/knowledge_base.hpp"

namespace ontoplan::cli {

struct EndpointOptions {
  std::string db;
  std::vector<std::string> rules;  // rule files added to the database's before serving
  std::string bind = "127.0.0.1";
  int port = 3030;  // 0: any free port (printed)
  bool allowUpdate = false;
  std::string token;           // when set, updates need `Authorization: Bearer <token>`
  double timeoutSeconds = 30;  // per query or update
  std::size_t maxRequestBytes = 16u << 20;
  knowledge::KnowledgeBaseOptions knowledge;
};

/// Serves until SIGINT or SIGTERM; prints "listening on http://HOST:PORT/sparql" first. Returns
/// the exit status (0 after a signal, 1 when the address cannot be bound).
int runEndpoint(const EndpointOptions& options);

}  // namespace ontoplan::cli
