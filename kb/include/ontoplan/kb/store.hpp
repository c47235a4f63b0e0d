#pragma once
// The knowledge base: dictionary, triple index, prefixes, revisions and change subscribers.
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
};

/// A batch of additions and removals that commits atomically. Operations on the same triple
/// resolve in call order (the last one wins). Destroying an uncommitted transaction discards it.
/// Example: auto tx = store.begin(); tx.add(s, p, o); tx.remove(t); tx.commit();
class Transaction {
 public:
  explicit Transaction(Store& store) : store_(&store) {}
  void add(const Triple& t) { ops_.push_back({t, true}); }
  void add(TermId s, TermId p, TermId o) { add(Triple{s, p, o}); }
  void add(const Term& s, const Term& p, const Term& o);
  /// Adds many triples at once (a bulk load), without per-triple bookkeeping.
  void addAll(std::vector<Triple> triples);
  void remove(const Triple& t) { ops_.push_back({t, false}); }
  /// Declares (or redeclares) a prefix as part of this transaction.
  void declarePrefix(std::string prefix, std::string iri) {
    prefixes_.emplace_back(std::move(prefix), std::move(iri));
  }
  void remove(const Term& s, const Term& p, const Term& o);
  std::size_t pending() const { return ops_.size() + bulk_.size(); }
  /// Applies the batch, bumps the revision and publishes one ChangeEvent. A batch that changes
  /// nothing (no triple, no prefix) keeps the revision and publishes nothing. Returns the event.
  const ChangeEvent& commit();
  void clear() {
    ops_.clear();
    bulk_.clear();
    prefixes_.clear();
  }

 private:
  struct Op {
    Triple t;
    bool add;
  };
  Store* store_;
  std::vector<Op> ops_;
  std::vector<Triple> bulk_;
  std::vector<std::pair<std::string, std::string>> prefixes_;
  ChangeEvent last_;
};

/// An in-memory RDF store of id triples (see TripleIndex), whose only way of changing is a
/// committed Transaction. Every commit increments the revision and notifies subscribers with
/// one ChangeEvent, so reasoners and executors hang off a single source of change.
/// Single-threaded: callers serialise access.
class Store {
 public:
  using Subscriber = std::function<void(const ChangeEvent&)>;
  using SubscriptionId = std::size_t;

  Store();

  Dictionary& dictionary() { return dict_; }
  const Dictionary& dictionary() const { return dict_; }
  const PrefixMap& prefixes() const { return prefixes_; }
  const TripleIndex& index() const { return index_; }

  Revision revision() const { return revision_; }
  std::size_t size() const { return index_.size(); }
  bool contains(const Triple& t) const { return index_.contains(t); }
  TripleCursor match(const TriplePattern& q) const { return index_.match(q); }

  TermId intern(const Term& t) { return dict_.intern(t); }
  /// The id of `t`, or kNoTerm when the store has never seen it.
  TermId lookup(const Term& t) const { return dict_.find(t).value_or(kNoTerm); }

  Transaction begin() { return Transaction(*this); }
  SubscriptionId subscribe(Subscriber fn);
  void unsubscribe(SubscriptionId id);
  void setJournal(CommitJournal* journal) { journal_ = journal; }

  /// Replaces the whole content at a given revision without publishing (used when reopening
  /// a persisted store).
  void restore(std::vector<Triple> triples, Revision revision, PrefixMap prefixes);
  /// All triples, sorted in SPO id order.
  std::vector<Triple> triples() const;

 private:
  friend class Transaction;
  ChangeEvent apply(std::vector<Triple> adds, std::vector<Triple> removes,
                    const std::vector<std::pair<std::string, std::string>>& prefixes);

  Dictionary dict_;
  PrefixMap prefixes_;
  TripleIndex index_;
  Revision revision_ = 0;
  std::size_t persistedTerms_ = 0;
  CommitJournal* journal_ = nullptr;
  std::vector<std::pair<SubscriptionId, Subscriber>> subscribers_;
  SubscriptionId nextSubscription_ = 1;
};

}  // namespace ontoplan::kb
