#include "ontoplan/kb/store.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace ontoplan::kb {

void Transaction::add(const Term& s, const Term& p, const Term& o) {
  auto& d = store_->dictionary();
  add(d.intern(s), d.intern(p), d.intern(o));
}

void Transaction::remove(const Term& s, const Term& p, const Term& o) {
  TermId ids[3] = {store_->lookup(s), store_->lookup(p), store_->lookup(o)};
  if (ids[0] == kNoTerm || ids[1] == kNoTerm || ids[2] == kNoTerm) return;  // never present
  remove(Triple{ids[0], ids[1], ids[2]});
}

void Transaction::addAll(std::vector<Triple> triples, Graph g) {
  if (!ops_.empty()) {  // keep call order with the operations already queued
    for (const auto& t : triples) add(t, g);
    return;
  }
  auto& bulk = g == Graph::Asserted ? bulk_ : bulkDerived_;
  if (bulk.empty()) {
    bulk = std::move(triples);
  } else {
    bulk.insert(bulk.end(), triples.begin(), triples.end());
  }
}

const ChangeEvent& Transaction::commit() {
  Store::Batch batch;
  // Bulk additions precede every queued operation.
  batch.assertedAdds = std::move(bulk_);
  bulk_.clear();
  batch.derivedAdds = std::move(bulkDerived_);
  bulkDerived_.clear();
  // Without removals the order of operations cannot matter (adding twice is adding once; a
  // triple added to both graphs is sorted out by apply), so no sort is needed: the reasoner
  // commits millions of derived additions this way.
  bool onlyAdds = std::all_of(ops_.begin(), ops_.end(), [](const Op& op) { return op.add; });
  if (onlyAdds) {
    for (const auto& op : ops_)
      (op.graph == Graph::Asserted ? batch.assertedAdds : batch.derivedAdds).push_back(op.t);
  } else {
    // Mixed batch: per graph, the last operation on each triple wins.
    std::vector<Op> all;
    all.reserve(batch.assertedAdds.size() + batch.derivedAdds.size() + ops_.size());
    for (const auto& t : batch.assertedAdds) all.push_back({t, true, Graph::Asserted});
    for (const auto& t : batch.derivedAdds) all.push_back({t, true, Graph::Derived});
    all.insert(all.end(), ops_.begin(), ops_.end());
    batch.assertedAdds.clear();
    batch.derivedAdds.clear();
    std::vector<std::size_t> order(all.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto key = [&](std::size_t i) { return std::pair{all[i].graph, all[i].t}; };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (i + 1 < order.size() && key(order[i + 1]) == key(order[i])) continue;
      const auto& op = all[order[i]];
      if (op.graph == Graph::Asserted)
        (op.add ? batch.assertedAdds : batch.assertedRemoves).push_back(op.t);
      else
        (op.add ? batch.derivedAdds : batch.derivedRemoves).push_back(op.t);
    }
  }
  ops_.clear();
  auto prefixes = std::move(prefixes_);
  prefixes_.clear();
  last_ = store_->apply(std::move(batch), prefixes);
  return last_;
}

Store::Store() : prefixes_(PrefixMap::withStandardPrefixes()) {}

void Store::setJournal(CommitJournal* journal) {
  if (openGroups_ > 0 && journal)
    throw std::logic_error("a journal cannot be attached while a commit group is open");
  // Detached first, so that a journal whose last write fails is not left attached.
  CommitJournal* old = std::exchange(journal_, journal);
  if (openGroups_ > 0 && old) old->endGroup();  // the journal is going away: it writes the group
}

CommitGroup::CommitGroup(Store& store) : store_(&store) {
  if (store_->openGroups_++ == 0 && store_->journal_) {
    try {
      store_->journal_->beginGroup();
    } catch (...) {
      --store_->openGroups_;
      throw;
    }
  }
}

void CommitGroup::close() {
  if (!store_) return;
  Store* store = std::exchange(store_, nullptr);
  if (--store->openGroups_ > 0) return;
  const bool abandoned = std::exchange(store->groupAbandoned_, false);
  if (!store->journal_) return;
  if (abandoned)
    store->journal_->abortGroup();
  else
    store->journal_->endGroup();
}

void CommitGroup::abandon() {
  if (!store_) return;
  store_->groupAbandoned_ = true;  // the outermost group, when it closes
  close();
}

CommitGroup::~CommitGroup() {
  try {
    close();
  } catch (...) {  // destructors do not throw: a caller that must know calls close()
  }
}

Store::SubscriptionId Store::subscribe(Subscriber fn) {
  auto id = nextSubscription_++;
  subscribers_.emplace_back(id, std::move(fn));
  return id;
}

void Store::unsubscribe(SubscriptionId id) {
  std::erase_if(subscribers_, [id](const auto& e) { return e.first == id; });
  std::erase_if(hooks_, [id](const auto& e) { return e.first == id; });
}

Store::SubscriptionId Store::addCommitHook(Subscriber fn) {
  auto id = nextSubscription_++;
  hooks_.emplace_back(id, std::move(fn));
  return id;
}

PredicateStats Store::predicateStats(TermId p) const {
  auto a = asserted_.predicateStats(p), d = derived_.predicateStats(p);
  return {a.triples + d.triples,
          std::max(a.subjects, d.subjects) + std::min(a.subjects, d.subjects) / 2,
          std::max(a.objects, d.objects) + std::min(a.objects, d.objects) / 2};
}

std::size_t Store::memoryBytes() const {
  return dict_.memoryBytes() + asserted_.memoryBytes() + derived_.memoryBytes();
}

namespace {
void sortUnique(std::vector<Triple>& v, std::size_t idLimit) {
  radixSortSpo(v, idLimit);
  v.erase(std::unique(v.begin(), v.end()), v.end());
}
std::vector<Triple> setUnion(const std::vector<Triple>& a, const std::vector<Triple>& b) {
  std::vector<Triple> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}
std::vector<Triple> setMinus(const std::vector<Triple>& a, const std::vector<Triple>& b) {
  std::vector<Triple> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}
}  // namespace

ChangeEvent Store::apply(Batch b,
                         const std::vector<std::pair<std::string, std::string>>& prefixes) {
  const std::size_t limit = dict_.size();
  for (auto* v : {&b.assertedAdds, &b.assertedRemoves, &b.derivedAdds, &b.derivedRemoves})
    sortUnique(*v, limit);
  ChangeEvent ev;
  // Asserted graph.
  if (asserted_.size() > 0)
    std::erase_if(b.assertedAdds, [&](const Triple& t) { return asserted_.contains(t); });
  std::erase_if(b.assertedRemoves, [&](const Triple& t) { return !asserted_.contains(t); });
  // Derived graph: nothing asserted (before or after this commit) is also derived.
  std::erase_if(b.derivedAdds, [&](const Triple& t) {
    bool assertedAfter =
        (asserted_.contains(t) &&
         !std::binary_search(b.assertedRemoves.begin(), b.assertedRemoves.end(), t)) ||
        std::binary_search(b.assertedAdds.begin(), b.assertedAdds.end(), t);
    return assertedAfter || derived_.contains(t);
  });
  std::erase_if(b.derivedRemoves, [&](const Triple& t) { return !derived_.contains(t); });
  // Asserting a derived triple moves it out of the derived graph.
  std::vector<Triple> moved;
  if (derived_.size() > 0)
    for (const auto& t : b.assertedAdds)
      if (derived_.contains(t)) moved.push_back(t);
  ev.derivedRemoved = setUnion(b.derivedRemoves, moved);
  ev.derivedAdded = std::move(b.derivedAdds);
  ev.assertedAdded = std::move(b.assertedAdds);
  ev.assertedRemoved = std::move(b.assertedRemoves);
  // Visible changes.
  ev.added = setUnion(setMinus(ev.assertedAdded, moved), ev.derivedAdded);
  ev.removed = setUnion(ev.assertedRemoved, b.derivedRemoves);

  PrefixMap newPrefixes = prefixes_;
  for (const auto& [p, iri] : prefixes) newPrefixes.set(p, iri);
  bool prefixesChanged = !(newPrefixes == prefixes_);
  ev.firstNewTerm = persistedTerms_;
  bool any = !ev.assertedAdded.empty() || !ev.assertedRemoved.empty() || !ev.derivedAdded.empty() ||
             !ev.derivedRemoved.empty();
  if (!any && !prefixesChanged) {
    ev.revision = revision_;
    return ev;
  }
  ev.revision = revision_ + 1;
  if (prefixesChanged) ev.prefixes = &newPrefixes;
  if (journal_) journal_->persist(*this, ev);  // throws: nothing changed
  derived_.erase(ev.derivedRemoved);
  asserted_.erase(ev.assertedRemoved);
  asserted_.insert(ev.assertedAdded);
  derived_.insert(ev.derivedAdded);
  revision_ = ev.revision;
  persistedTerms_ = dict_.size();
  if (prefixesChanged) {
    prefixes_ = std::move(newPrefixes);
    ev.prefixes = &prefixes_;
  }
  for (const auto& [id, fn] : subscribers_) fn(ev);
  auto hooks = hooks_;  // a hook may commit, and so re-enter apply
  for (const auto& [id, fn] : hooks) fn(ev);
  return ev;
}

void Store::restore(std::vector<Triple> asserted, std::vector<Triple> derived, Revision revision,
                    PrefixMap prefixes) {
  asserted_.assign(std::move(asserted));
  derived_.assign(std::move(derived));
  revision_ = revision;
  prefixes_ = std::move(prefixes);
  persistedTerms_ = dict_.size();
}

std::vector<Triple> Store::triples(Graph g) const {
  return graph(g).triples();
}

std::vector<Triple> Store::triples() const {
  return setUnion(triples(Graph::Asserted), triples(Graph::Derived));
}

}  // namespace ontoplan::kb
