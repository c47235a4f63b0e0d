#pragma once
// The knowledge base: dictionary, asserted and derived triples, prefixes, revisions and change
// subscribers.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ontoplan/kb/change_event.hpp"
#include "ontoplan/kb/dictionary.hpp"
#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/triple_index.hpp"

namespace ontoplan::kb {

class Store;

/// Receives every commit before it is applied in memory; if `persist` throws, the commit is
/// abandoned and the store is unchanged. SQLite persistence is one.
class CommitJournal {
 public:
  virtual ~CommitJournal() = default;
  virtual void persist(const Store& store, const ChangeEvent& change) = 0;
  /// The commits persisted between these two calls reach the disk together (see CommitGroup).
  virtual void beginGroup() {}
  virtual void endGroup() {}
  /// Discards the group's commits instead of writing them (see CommitGroup::abandon).
  virtual void abortGroup() {}
};

/// A scope whose commits persist as one: while it is open the journal keeps every commit in one
/// durable transaction, written when the group closes, so that a crash leaves the store on disk
/// as it was before the group or after it, never in between (a sonar ping's circles, its
/// roadmap and its views, each with what the reasoner derived from it). Commits are still
/// applied and published one by one, in memory. Groups nest; the outermost one writes.
/// close() reports a failed write; the destructor closes an open group and cannot.
class CommitGroup {
 public:
  explicit CommitGroup(Store& store);
  ~CommitGroup();
  CommitGroup(const CommitGroup&) = delete;
  CommitGroup& operator=(const CommitGroup&) = delete;
  void close();
  /// Ends this group, and the outermost one when it closes, without writing: the journal drops
  /// their commits. The store in memory keeps them (commits are applied one by one): the caller
  /// replaces it with a fresh load.
  void abandon();

 private:
  Store* store_;
};

/// Which of the store's two graphs a triple belongs to: what was said (loaded files, sensors,
/// users) or what the rules concluded. A triple is in at most one: asserting a derived triple
/// moves it.
enum class Graph : std::uint8_t { Asserted, Derived };

/// A batch of additions and removals that commits atomically. Operations on the same triple and
/// graph resolve in call order (the last one wins). Destroying an uncommitted transaction
/// discards it. Example: auto tx = store.begin(); tx.add(s, p, o); tx.remove(t); tx.commit();
class Transaction {
 public:
  explicit Transaction(Store& store) : store_(&store) {}
  void add(const Triple& t, Graph g = Graph::Asserted) { ops_.push_back({t, true, g}); }
  void add(TermId s, TermId p, TermId o) { add(Triple{s, p, o}); }
  void add(const Term& s, const Term& p, const Term& o);
  /// Adds many triples at once (a bulk load, a reasoner's closure), without per-triple
  /// bookkeeping; they precede the operations queued after them.
  void addAll(std::vector<Triple> triples, Graph g = Graph::Asserted);
  void remove(const Triple& t, Graph g = Graph::Asserted) { ops_.push_back({t, false, g}); }
  void remove(const Term& s, const Term& p, const Term& o);
  /// Declares (or redeclares) a prefix as part of this transaction.
  void declarePrefix(std::string prefix, std::string iri) {
    prefixes_.emplace_back(std::move(prefix), std::move(iri));
  }
  std::size_t pending() const { return ops_.size() + bulk_.size() + bulkDerived_.size(); }
  /// Applies the batch, bumps the revision and publishes one ChangeEvent. A batch that changes
  /// nothing (no triple, no prefix) keeps the revision and publishes nothing. Returns the event.
  const ChangeEvent& commit();
  void clear() {
    ops_.clear();
    bulk_.clear();
    bulkDerived_.clear();
    prefixes_.clear();
  }

 private:
  struct Op {
    Triple t;
    bool add;
    Graph graph;
  };
  Store* store_;
  std::vector<Op> ops_;
  std::vector<Triple> bulk_, bulkDerived_;
  std::vector<std::pair<std::string, std::string>> prefixes_;
  ChangeEvent last_;
};

/// Iterates the matches of a pattern in the asserted graph, then in the derived one.
class StoreCursor {
 public:
  StoreCursor(TripleCursor asserted, TripleCursor derived) : a_(asserted), d_(derived) {}
  bool next(Triple& out) { return a_.next(out) || d_.next(out); }

 private:
  TripleCursor a_, d_;
};

/// An in-memory RDF store of id triples (see TripleIndex) in two disjoint graphs, asserted and
/// derived, whose only way of changing is a committed Transaction. Every commit increments the
/// revision and notifies subscribers with one ChangeEvent, so reasoners and executors hang off
/// a single source of change. Queries see both graphs. Single-threaded: callers serialise access.
class Store {
 public:
  using Subscriber = std::function<void(const ChangeEvent&)>;
  using SubscriptionId = std::size_t;

  Store();

  Dictionary& dictionary() { return dict_; }
  const Dictionary& dictionary() const { return dict_; }
  const PrefixMap& prefixes() const { return prefixes_; }
  const TripleIndex& graph(Graph g) const { return g == Graph::Asserted ? asserted_ : derived_; }

  Revision revision() const { return revision_; }
  std::size_t size() const { return asserted_.size() + derived_.size(); }
  bool contains(const Triple& t) const { return asserted_.contains(t) || derived_.contains(t); }
  bool isAsserted(const Triple& t) const { return asserted_.contains(t); }
  bool isDerived(const Triple& t) const { return derived_.contains(t); }
  StoreCursor match(const TriplePattern& q) const {
    return {asserted_.match(q), derived_.match(q)};
  }
  /// Upper bound of the matches of `q` (index range sizes), for join ordering.
  std::size_t estimate(const TriplePattern& q) const {
    return asserted_.estimate(q) + derived_.estimate(q);
  }
  PredicateStats predicateStats(TermId p) const;
  std::size_t memoryBytes() const;

  TermId intern(const Term& t) { return dict_.intern(t); }
  /// The id of `t`, or kNoTerm when the store has never seen it.
  TermId lookup(const Term& t) const { return dict_.find(t).value_or(kNoTerm); }

  Transaction begin() { return Transaction(*this); }
  SubscriptionId subscribe(Subscriber fn);
  void unsubscribe(SubscriptionId id);
  /// A maintainer (the reasoner) runs after every subscriber has seen a commit, and may commit
  /// a follow-up transaction of its own; that one is delivered in order, as the next revision.
  SubscriptionId addCommitHook(Subscriber fn);
  /// Attaches (or, with nullptr, detaches) the journal; not while a CommitGroup is open.
  void setJournal(CommitJournal* journal);

  /// Replaces the whole content at a given revision without publishing (used when reopening
  /// a persisted store).
  void restore(std::vector<Triple> asserted, std::vector<Triple> derived, Revision revision,
               PrefixMap prefixes);
  /// All triples of both graphs (or of one), sorted in SPO id order.
  std::vector<Triple> triples() const;
  std::vector<Triple> triples(Graph g) const;

 private:
  friend class Transaction;
  friend class CommitGroup;
  struct Batch {
    std::vector<Triple> assertedAdds, assertedRemoves, derivedAdds, derivedRemoves;
  };
  ChangeEvent apply(Batch batch, const std::vector<std::pair<std::string, std::string>>& prefixes);

  Dictionary dict_;
  PrefixMap prefixes_;
  TripleIndex asserted_, derived_;
  Revision revision_ = 0;
  std::size_t persistedTerms_ = 0;
  CommitJournal* journal_ = nullptr;
  std::size_t openGroups_ = 0;
  bool groupAbandoned_ = false;  // a group in the open ones was abandoned
  std::vector<std::pair<SubscriptionId, Subscriber>> subscribers_;
  std::vector<std::pair<SubscriptionId, Subscriber>> hooks_;
  SubscriptionId nextSubscription_ = 1;
};

}  // namespace ontoplan::kb
