#include "ontoplan/kb/store.hpp"

#include <algorithm>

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

void Transaction::addAll(std::vector<Triple> triples) {
  if (!ops_.empty()) {  // keep call order with the operations already queued
    for (const auto& t : triples) add(t);
    return;
  }
  if (bulk_.empty()) {
    bulk_ = std::move(triples);
  } else {
    bulk_.insert(bulk_.end(), triples.begin(), triples.end());
  }
}

const ChangeEvent& Transaction::commit() {
  // Bulk additions precede every queued operation.
  std::vector<Triple> adds = std::move(bulk_), removes;
  bulk_.clear();
  bool anyRemove = std::any_of(ops_.begin(), ops_.end(), [](const Op& op) { return !op.add; });
  if (!anyRemove) {
    adds.reserve(adds.size() + ops_.size());
    for (const auto& op : ops_) adds.push_back(op.t);
  } else {
    // Mixed batch: the last operation on each triple wins.
    std::vector<Op> all;
    all.reserve(adds.size() + ops_.size());
    for (const auto& t : adds) all.push_back({t, true});
    all.insert(all.end(), ops_.begin(), ops_.end());
    adds.clear();
    std::vector<std::size_t> order(all.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return all[a].t < all[b].t; });
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (i + 1 < order.size() && all[order[i + 1]].t == all[order[i]].t) continue;
      const auto& op = all[order[i]];
      (op.add ? adds : removes).push_back(op.t);
    }
  }
  ops_.clear();
  auto prefixes = std::move(prefixes_);
  prefixes_.clear();
  last_ = store_->apply(std::move(adds), std::move(removes), prefixes);
  return last_;
}

Store::Store() : prefixes_(PrefixMap::withStandardPrefixes()) {}

Store::SubscriptionId Store::subscribe(Subscriber fn) {
  auto id = nextSubscription_++;
  subscribers_.emplace_back(id, std::move(fn));
  return id;
}

void Store::unsubscribe(SubscriptionId id) {
  std::erase_if(subscribers_, [id](const auto& e) { return e.first == id; });
}

ChangeEvent Store::apply(std::vector<Triple> adds, std::vector<Triple> removes,
                         const std::vector<std::pair<std::string, std::string>>& prefixes) {
  radixSortSpo(adds, dict_.size());
  adds.erase(std::unique(adds.begin(), adds.end()), adds.end());
  if (index_.size() > 0) std::erase_if(adds, [&](const Triple& t) { return index_.contains(t); });
  radixSortSpo(removes, dict_.size());
  removes.erase(std::unique(removes.begin(), removes.end()), removes.end());
  std::erase_if(removes, [&](const Triple& t) { return !index_.contains(t); });

  PrefixMap newPrefixes = prefixes_;
  for (const auto& [p, iri] : prefixes) newPrefixes.set(p, iri);
  bool prefixesChanged = !(newPrefixes == prefixes_);

  ChangeEvent ev;
  ev.firstNewTerm = persistedTerms_;
  if (adds.empty() && removes.empty() && !prefixesChanged) {
    ev.revision = revision_;
    return ev;
  }
  if (prefixesChanged) ev.prefixes = &newPrefixes;
  ev.revision = revision_ + 1;
  ev.added = std::move(adds);
  ev.removed = std::move(removes);
  if (journal_) journal_->persist(*this, ev);  // throws: nothing changed
  index_.erase(ev.removed);
  index_.insert(ev.added);
  revision_ = ev.revision;
  persistedTerms_ = dict_.size();
  if (prefixesChanged) {
    prefixes_ = std::move(newPrefixes);
    ev.prefixes = &prefixes_;
  }
  for (const auto& [id, fn] : subscribers_) fn(ev);
  return ev;
}

void Store::restore(std::vector<Triple> triples, Revision revision, PrefixMap prefixes) {
  index_.assign(std::move(triples));
  prefixes_ = std::move(prefixes);
  revision_ = revision;
  persistedTerms_ = dict_.size();
}

std::vector<Triple> Store::triples() const {
  std::vector<Triple> out;
  out.reserve(size());
  auto c = index_.match({});
  Triple t;
  while (c.next(t)) out.push_back(t);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ontoplan::kb
