#include <gtest/gtest.h>

#include "ontoplan/kb/store.hpp"

using namespace ontoplan::kb;

namespace {
Term node(const std::string& local) {
  return Term::iri("http://ex.org/" + local);
}

struct FailingJournal : CommitJournal {
  void persist(const Store&, const ChangeEvent&) override { throw std::runtime_error("disk full"); }
};
}  // namespace

TEST(Store, CommitPublishesOneEventWithTheRealChange) {
  Store store;
  std::vector<ChangeEvent> events;
  store.subscribe([&](const ChangeEvent& e) { events.push_back(e); });
  {
    auto tx = store.begin();
    tx.add(node("a"), node("p"), node("b"));
    tx.add(node("a"), node("p"), node("c"));
    tx.add(node("a"), node("p"), node("b"));  // duplicate within the batch
    tx.commit();
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].revision, 1u);
  EXPECT_EQ(events[0].added.size(), 2u);
  EXPECT_TRUE(events[0].removed.empty());
  EXPECT_EQ(store.revision(), 1u);
  EXPECT_EQ(store.size(), 2u);

  {
    auto tx = store.begin();
    tx.add(node("a"), node("p"), node("b"));     // already present: no change
    tx.remove(node("a"), node("p"), node("c"));  // present: removed
    tx.remove(node("x"), node("p"), node("y"));  // never existed: no change
    tx.add(node("d"), node("p"), node("e"));
    tx.commit();
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].revision, 2u);
  ASSERT_EQ(events[1].added.size(), 1u);
  ASSERT_EQ(events[1].removed.size(), 1u);
  EXPECT_EQ(store.dictionary().term(events[1].removed[0].o), node("c"));
  EXPECT_EQ(store.size(), 2u);
}

TEST(Store, NoOpCommitKeepsRevisionAndPublishesNothing) {
  Store store;
  int events = 0;
  store.subscribe([&](const ChangeEvent&) { ++events; });
  auto tx = store.begin();
  tx.add(node("a"), node("p"), node("b"));
  tx.commit();
  tx.add(node("a"), node("p"), node("b"));
  tx.commit();
  EXPECT_EQ(events, 1);
  EXPECT_EQ(store.revision(), 1u);
}

TEST(Store, LastOperationOnATripleWins) {
  Store store;
  auto tx = store.begin();
  tx.add(node("a"), node("p"), node("b"));
  tx.remove(node("a"), node("p"), node("b"));
  tx.commit();
  EXPECT_EQ(store.size(), 0u);
  tx.add(node("a"), node("p"), node("b"));
  tx.commit();
  auto t = Triple{store.lookup(node("a")), store.lookup(node("p")), store.lookup(node("b"))};
  tx.remove(t);
  tx.add(t);
  auto ev = tx.commit();
  EXPECT_TRUE(ev.added.empty());
  EXPECT_TRUE(ev.removed.empty());
  EXPECT_TRUE(store.contains(t));
}

TEST(Store, FailingJournalLeavesStoreUnchanged) {
  Store store;
  auto tx = store.begin();
  tx.add(node("a"), node("p"), node("b"));
  tx.commit();
  FailingJournal journal;
  store.setJournal(&journal);
  int events = 0;
  store.subscribe([&](const ChangeEvent&) { ++events; });
  tx.add(node("c"), node("p"), node("d"));
  tx.remove(node("a"), node("p"), node("b"));
  EXPECT_THROW(tx.commit(), std::runtime_error);
  EXPECT_EQ(events, 0);
  EXPECT_EQ(store.revision(), 1u);
  EXPECT_EQ(store.size(), 1u);
  EXPECT_TRUE(
      store.contains({store.lookup(node("a")), store.lookup(node("p")), store.lookup(node("b"))}));
  store.setJournal(nullptr);
}

TEST(Store, UnsubscribeStopsEvents) {
  Store store;
  int events = 0;
  auto id = store.subscribe([&](const ChangeEvent&) { ++events; });
  auto tx = store.begin();
  tx.add(node("a"), node("p"), node("b"));
  tx.commit();
  store.unsubscribe(id);
  tx.add(node("a"), node("p"), node("c"));
  tx.commit();
  EXPECT_EQ(events, 1);
}

TEST(Store, LargeMixedBatch) {
  Store store;
  auto tx = store.begin();
  for (int i = 0; i < 10000; ++i)
    tx.add(node("s" + std::to_string(i)), node("p"), Term::integer(i));
  tx.commit();
  for (int i = 0; i < 10000; i += 2)
    tx.remove(node("s" + std::to_string(i)), node("p"), Term::integer(i));
  for (int i = 0; i < 100; ++i) tx.add(node("t" + std::to_string(i)), node("p"), Term::integer(i));
  auto ev = tx.commit();
  EXPECT_EQ(ev.removed.size(), 5000u);
  EXPECT_EQ(ev.added.size(), 100u);
  EXPECT_EQ(store.size(), 5100u);
}

TEST(Store, DerivedTriplesAreAGraphOfTheirOwn) {
  Store store;
  auto a = store.intern(node("a")), p = store.intern(node("p")), b = store.intern(node("b")),
       c = store.intern(node("c"));
  std::vector<ChangeEvent> events;
  store.subscribe([&](const ChangeEvent& e) { events.push_back(e); });
  auto tx = store.begin();
  tx.add({a, p, b});
  tx.add({a, p, c}, Graph::Derived);
  tx.add({a, p, b}, Graph::Derived);  // already asserted: not derived as well
  tx.commit();
  EXPECT_TRUE(store.isAsserted({a, p, b}));
  EXPECT_FALSE(store.isDerived({a, p, b}));
  EXPECT_TRUE(store.isDerived({a, p, c}));
  EXPECT_EQ(store.size(), 2u);
  EXPECT_EQ(events.back().added.size(), 2u);
  EXPECT_EQ(events.back().derivedAdded.size(), 1u);
  EXPECT_TRUE(events.back().changesAsserted());

  // Asserting a derived triple moves it: no visible change, both graph lists say so.
  tx.add({a, p, c});
  tx.commit();
  EXPECT_TRUE(events.back().added.empty());
  EXPECT_EQ(events.back().assertedAdded.size(), 1u);
  EXPECT_EQ(events.back().derivedRemoved.size(), 1u);
  EXPECT_TRUE(store.isAsserted({a, p, c}));
  EXPECT_FALSE(store.isDerived({a, p, c}));

  // A reasoner-only commit changes no asserted triple.
  tx.add({b, p, c}, Graph::Derived);
  tx.commit();
  EXPECT_FALSE(events.back().changesAsserted());
  tx.remove({b, p, c}, Graph::Derived);
  tx.remove({a, p, b}, Graph::Derived);  // not derived: ignored
  tx.commit();
  EXPECT_EQ(events.back().removed.size(), 1u);
  EXPECT_TRUE(store.contains({a, p, b}));
  std::size_t seen = 0;
  auto cur = store.match({a, kAny, kAny});
  Triple t;
  while (cur.next(t)) ++seen;
  EXPECT_EQ(seen, 2u);
}

// A bulk addition to the derived graph (a reasoner's closure) behaves as the same triples added
// one by one: unsorted and repeated input is fine, what is asserted is not derived as well,
// and operations queued after it win over it (a removal of one of its triples).
TEST(Store, BulkDerivedAdditionIsAddingEachTriple) {
  Store store;
  std::vector<TermId> n;
  for (int i = 0; i < 6; ++i) n.push_back(store.intern(node("n" + std::to_string(i))));
  const TermId p = store.intern(node("p"));
  {
    auto tx = store.begin();
    tx.add({n[0], p, n[1]});
    tx.commit();
  }
  std::vector<Triple> closure = {
      {n[3], p, n[4]}, {n[0], p, n[1]}, {n[1], p, n[2]}, {n[3], p, n[4]}, {n[2], p, n[5]}};
  auto tx = store.begin();
  tx.addAll(closure, Graph::Derived);
  tx.remove({n[2], p, n[5]}, Graph::Derived);  // queued after the bulk: it wins
  const auto& ev = tx.commit();
  EXPECT_EQ(ev.derivedAdded, (std::vector<Triple>{{n[1], p, n[2]}, {n[3], p, n[4]}}));
  EXPECT_TRUE(store.isAsserted({n[0], p, n[1]}));
  EXPECT_FALSE(store.isDerived({n[0], p, n[1]}));
  EXPECT_FALSE(store.contains({n[2], p, n[5]}));
  EXPECT_EQ(store.graph(Graph::Derived).size(), 2u);
  // Without queued operations a bulk is taken as it is (the reasoner's first run).
  auto again = store.begin();
  again.addAll({{n[5], p, n[0]}, {n[4], p, n[0]}}, Graph::Derived);
  EXPECT_EQ(again.commit().derivedAdded.size(), 2u);
  EXPECT_EQ(store.graph(Graph::Derived).size(), 4u);
}
