// The SPARQL 1.1 Protocol and Graph Store Protocol over cpp-httplib (Debian's libcpp-httplib,
// a kept HTTP server library). Requests are served one at a time against the knowledge base
// (it is one process's view of the database; other processes' commits are picked up before
// each request). The only translation unit that includes httplib.h.
#include "sparql_endpoint.hpp"

#include <httplib.h>
#include <signal.h>

#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "ontoplan/sparql/parser.hpp"
#include "ontoplan/sparql/results.hpp"
#include "ontoplan/sparql/update.hpp"

namespace ontoplan::cli {

namespace {

// The result format an Accept header asks for (JSON when it names none of ours).
std::pair<sparql::ResultFormat, std::string> negotiate(const std::string& accept,
                                                       sparql::Query::Form form) {
  if (form == sparql::Query::Form::Construct || form == sparql::Query::Form::Describe)
    return {sparql::ResultFormat::NTriples, "application/n-triples"};
  if (accept.find("application/sparql-results+xml") != std::string::npos)
    return {sparql::ResultFormat::Xml, "application/sparql-results+xml"};
  if (accept.find("text/csv") != std::string::npos) return {sparql::ResultFormat::Csv, "text/csv"};
  if (accept.find("text/tab-separated-values") != std::string::npos)
    return {sparql::ResultFormat::Tsv, "text/tab-separated-values"};
  return {sparql::ResultFormat::Json, "application/sparql-results+json"};
}

void fail(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(message + "\n", "text/plain; charset=utf-8");
}

class Endpoint {
 public:
  explicit Endpoint(const EndpointOptions& o) : options_(o), kb_(o.db, o.knowledge) {
    for (const auto& r : o.rules) {
      bool loaded = false;
      for (const auto& f : kb_.ruleFiles()) loaded = loaded || f.name == r;
      if (!loaded) kb_.addRuleFile(r);
    }
  }

  void install(httplib::Server& server) {
    server.set_payload_max_length(options_.maxRequestBytes);
    server.Get("/sparql", [this](const httplib::Request& req, httplib::Response& res) {
      if (!req.has_param("query")) return fail(res, 400, "give the query in ?query=");
      query(req.get_param_value("query"), req, res);
    });
    server.Post("/sparql", [this](const httplib::Request& req, httplib::Response& res) {
      std::string type = req.get_header_value("Content-Type");
      if (type.rfind("application/sparql-query", 0) == 0) return query(req.body, req, res);
      if (type.rfind("application/sparql-update", 0) == 0) return update(req.body, req, res);
      if (type.rfind("application/x-www-form-urlencoded", 0) == 0) {
        if (req.has_param("query")) return query(req.get_param_value("query"), req, res);
        if (req.has_param("update")) return update(req.get_param_value("update"), req, res);
        return fail(res, 400, "give query= or update=");
      }
      fail(res, 415,
           "send application/sparql-query, application/sparql-update or a form with query= or "
           "update=");
    });
    auto graph = [this](const httplib::Request& req, httplib::Response& res) {
      if (req.has_param("graph"))
        return fail(res, 400, "named graphs are not supported: ontoplan has one default graph");
      graphStore(req, res);
    };
    server.Get("/data", graph);
    server.Put("/data", graph);
    server.Post("/data", graph);
    server.Delete("/data", graph);
  }

 private:
  void query(const std::string& text, const httplib::Request& req, httplib::Response& res) {
    std::lock_guard lock(mutex_);
    try {
      kb_.refresh();
      auto q = sparql::parseQuery(text, kb_.store().prefixes(), "query");
      sparql::QueryOptions qo;
      qo.deadline = deadline();
      auto result = sparql::runQuery(kb_.store(), q, qo);
      auto [format, type] = negotiate(req.get_header_value("Accept"), result.form);
      std::ostringstream out;
      sparql::writeResult(result, format, out);
      res.set_content(out.str(), type + "; charset=utf-8");
    } catch (const base::InputError& e) {
      fail(res, 400, e.what());
    } catch (const sparql::QueryTimeout&) {
      fail(res, 503,
           "the query ran past --timeout " + std::to_string(options_.timeoutSeconds) + " s");
    } catch (const std::exception& e) {
      fail(res, 400, e.what());
    }
  }

  bool mayUpdate(const httplib::Request& req, httplib::Response& res) {
    if (!options_.allowUpdate) {
      fail(res, 403, "updates are refused: start ontoplan serve with --allow-update");
      return false;
    }
    if (!options_.token.empty() &&
        req.get_header_value("Authorization") != "Bearer " + options_.token) {
      res.set_header("WWW-Authenticate", "Bearer");
      fail(res, 401, "updates need the header Authorization: Bearer <token>");
      return false;
    }
    return true;
  }

  void update(const std::string& text, const httplib::Request& req, httplib::Response& res) {
    if (!mayUpdate(req, res)) return;
    std::lock_guard lock(mutex_);
    try {
      kb_.refresh();
      auto request = sparql::parseUpdate(text, kb_.store().prefixes(), "update");
      sparql::UpdateStats stats;
      kb_.change([&](kb::Store& s) { stats = sparql::applyUpdate(s, request); });
      res.set_content("inserted " + std::to_string(stats.inserted) + ", deleted " +
                          std::to_string(stats.deleted) + " asserted triples\n",
                      "text/plain; charset=utf-8");
    } catch (const base::InputError& e) {
      fail(res, 400, e.what());
    } catch (const reasoner::DerivationLimitExceeded& e) {
      fail(res, 503, e.what());
    } catch (const std::exception& e) {
      fail(res, 400, e.what());
    }
  }

  // The Graph Store Protocol on the default graph (?default): GET reads it; PUT replaces,
  // POST adds to, DELETE empties its asserted triples.
  void graphStore(const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("default")) return fail(res, 400, "give ?default (the one graph)");
    if (req.method == "GET") {
      std::lock_guard lock(mutex_);
      kb_.refresh();
      std::ostringstream out;
      bool turtle = req.get_header_value("Accept").find("text/turtle") != std::string::npos;
      if (turtle)
        kb::writeTurtle(kb_.store(), out);
      else
        kb::writeNTriples(kb_.store(), out);
      res.set_content(out.str(), turtle ? "text/turtle; charset=utf-8" : "application/n-triples");
      return;
    }
    if (!mayUpdate(req, res)) return;
    std::string type = req.get_header_value("Content-Type");
    kb::RdfSyntax syntax = type.rfind("text/turtle", 0) == 0           ? kb::RdfSyntax::Turtle
                           : type.rfind("application/rdf+xml", 0) == 0 ? kb::RdfSyntax::RdfXml
                                                                       : kb::RdfSyntax::NTriples;
    std::lock_guard lock(mutex_);
    try {
      kb_.refresh();
      kb_.change([&](kb::Store& s) {
        if (req.method == "PUT" || req.method == "DELETE") {
          auto all = s.triples(kb::Graph::Asserted);
          auto tx = s.begin();
          for (const auto& t : all) tx.remove(t, kb::Graph::Asserted);
          tx.commit();
        }
        if (req.method == "PUT" || req.method == "POST") {
          kb::RdfLoader loader(s);
          loader.addText(req.body, syntax, "request", "http://localhost/data");
          loader.commit();
        }
      });
      res.status = req.method == "DELETE" ? 204 : 200;
    } catch (const base::InputError& e) {
      fail(res, 400, e.what());
    } catch (const std::exception& e) {
      fail(res, 400, e.what());
    }
  }

  std::chrono::steady_clock::time_point deadline() const {
    return std::chrono::steady_clock::now() +
           std::chrono::milliseconds(static_cast<long long>(options_.timeoutSeconds * 1000));
  }

  EndpointOptions options_;
  knowledge::KnowledgeBase kb_;
  std::mutex mutex_;
};

}  // namespace

int runEndpoint(const EndpointOptions& options) {
  // SIGINT and SIGTERM stop the server from a thread that waits for them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  Endpoint endpoint(options);
  httplib::Server server;
  endpoint.install(server);
  int port = options.port;
  if (port == 0) {
    port = server.bind_to_any_port(options.bind.c_str());
    if (port < 0) {
      std::cerr << "ontoplan serve: cannot bind " << options.bind << '\n';
      return 1;
    }
  } else if (!server.bind_to_port(options.bind.c_str(), port)) {
    std::cerr << "ontoplan serve: cannot bind " << options.bind << ":" << port << '\n';
    return 1;
  }
  std::cout << "listening on http://" << options.bind << ":" << port << "/sparql" << std::endl;
  std::thread stopper([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    server.stop();
  });
  server.listen_after_bind();
  pthread_kill(stopper.native_handle(), SIGTERM);  // if the server stopped on its own
  stopper.join();
  return 0;
}

}  // namespace ontoplan::cli
