// The knowledge base as a robot's processes share it: views that went stale are caught,
// changes are all or nothing with what the rules derive, the rules live in the database, and
// several processes at once (and kill -9) lose nothing and corrupt nothing.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/knowledge/knowledge_base.hpp"

using namespace ontoplan;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("ontoplan-kb-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  static inline int counter = 0;
};

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

kb::Term ex(const std::string& local) {
  return kb::Term::iri("http://ex.org/" + local);
}

void add(knowledge::KnowledgeBase& base, const kb::Term& s, const kb::Term& p, const kb::Term& o) {
  base.change([&](kb::Store& store) {
    auto tx = store.begin();
    tx.add(s, p, o);
    tx.commit();
  });
}

bool has(const kb::Store& store, const kb::Term& s, const kb::Term& p, const kb::Term& o) {
  kb::Triple t{store.lookup(s), store.lookup(p), store.lookup(o)};
  return t.s != kb::kNoTerm && t.p != kb::kNoTerm && t.o != kb::kNoTerm && store.contains(t);
}

std::string ntriples(const kb::Store& s, std::optional<kb::Graph> g = std::nullopt) {
  std::ostringstream out;
  kb::writeNTriples(s, out, g);
  return out.str();
}

const char* kTransitive =
    "@prefix ex: <http://ex.org/>.\n[tr: (?a ex:p ?b) (?b ex:p ?c) -> (?a ex:p ?c)]\n"
    "[pq: (?a ex:q ?b) -> (?b ex:q ?a)]\n";

}  // namespace

// Two processes numbered new terms each from its own dictionary and wrote them over each
// other: one load's subjects came back with the other's literals.
TEST(SqliteStore, AWriteFromAStaleViewIsRefusedAndWritesNothing) {
  TempDir dir;
  const auto db = dir.file("kb.db");
  kb::Store a, b;
  kb::SqliteStore viewA(db, a), viewB(db, b);
  auto tx = a.begin();
  tx.add(ex("a"), ex("p"), kb::Term::literal("from a"));
  tx.commit();
  auto stale = b.begin();
  stale.add(ex("b"), ex("p"), kb::Term::literal("from b"));
  EXPECT_THROW(stale.commit(), kb::StaleView);
  EXPECT_EQ(b.size(), 0u);  // the view is as it was
  kb::Store c;
  kb::SqliteStore reread(db, c);
  EXPECT_EQ(ntriples(c), "<http://ex.org/a> <http://ex.org/p> \"from a\" .\n");
  // Brought up to date, the second view writes, next to what the first wrote.
  kb::Store fresh;
  viewB.rebind(fresh);
  auto again = fresh.begin();
  again.add(ex("b"), ex("p"), kb::Term::literal("from b"));
  again.commit();
  kb::Store d;
  kb::SqliteStore last(db, d);
  EXPECT_EQ(ntriples(d),
            "<http://ex.org/a> <http://ex.org/p> \"from a\" .\n"
            "<http://ex.org/b> <http://ex.org/p> \"from b\" .\n");
}

TEST(KnowledgeBase, AChangeOnAStaleViewRunsAgainOnTheFreshOne) {
  TempDir dir;
  const auto db = dir.file("kb.db");
  knowledge::KnowledgeBase a(db), b(db);
  add(a, ex("x"), ex("p"), ex("y"));
  int runs = 0;
  b.change([&](kb::Store& s) {
    ++runs;
    auto tx = s.begin();
    tx.add(ex("y"), ex("p"), ex("z"));
    tx.commit();
  });
  EXPECT_EQ(runs, 1);  // refused before it ran (the write lock comes first), then run once on
                       // a view that holds a's triple
  EXPECT_TRUE(has(b.store(), ex("x"), ex("p"), ex("y")));
  knowledge::KnowledgeBase c(db);
  EXPECT_EQ(c.store().size(), 2u);
  // A reader's view is brought up to date when it asks.
  EXPECT_TRUE(a.refresh());
  EXPECT_FALSE(a.refresh());
  EXPECT_TRUE(has(a.store(), ex("y"), ex("p"), ex("z")));
}

// The rule files are stored with the closure: a reopened database still has them, and a
// removal takes away what it alone supported (it stayed, served as true).
TEST(KnowledgeBase, RulesAreKeptWithTheDataAndMaintainedByEveryChange) {
  TempDir dir;
  const auto db = dir.file("kb.db");
  writeFile(dir.file("inc.rules"),
            "@prefix ex: <http://ex.org/>.\n[pq: (?a ex:q ?b) -> (?b ex:q ?a)]\n");
  writeFile(dir.file("main.rules"),
            "@include <inc.rules>.\n@prefix ex: <http://ex.org/>.\n"
            "[tr: (?a ex:p ?b) (?b ex:p ?c) -> (?a ex:p ?c)]\n");
  {
    knowledge::KnowledgeBase base(db);
    add(base, ex("a"), ex("p"), ex("b"));
    base.addRuleFile(dir.file("main.rules"));
    add(base, ex("b"), ex("p"), ex("c"));
    EXPECT_TRUE(has(base.store(), ex("a"), ex("p"), ex("c")));
    EXPECT_THROW(base.addRuleFile(dir.file("main.rules")), base::InputError);
  }
  fs::remove(dir.file("inc.rules"));  // the database holds its text
  knowledge::KnowledgeBase reopened(db);
  ASSERT_EQ(reopened.ruleFiles().size(), 2u);
  EXPECT_FALSE(reopened.ruleFiles()[0].included);
  EXPECT_TRUE(reopened.ruleFiles()[1].included);
  EXPECT_EQ(reopened.rules().rules.size(), 2u);
  reopened.change([&](kb::Store& s) {
    auto tx = s.begin();
    tx.remove(ex("b"), ex("p"), ex("c"));
    tx.add(ex("d"), ex("q"), ex("e"));
    tx.commit();
  });
  EXPECT_FALSE(has(reopened.store(), ex("a"), ex("p"), ex("c")));
  EXPECT_TRUE(has(reopened.store(), ex("e"), ex("q"), ex("d")));
  // Taking the rules away takes their conclusions.
  reopened.clearRules();
  EXPECT_EQ(reopened.store().graph(kb::Graph::Derived).size(), 0u);
  knowledge::KnowledgeBase third(db);
  EXPECT_TRUE(third.ruleFiles().empty());
  EXPECT_EQ(third.store().graph(kb::Graph::Derived).size(), 0u);
}

// An add that hit the derivation limit printed an error and kept the fact without its
// consequences (and 100k terms nothing used).
TEST(KnowledgeBase, AChangeStoppedByALimitLeavesEverythingAsItWas) {
  TempDir dir;
  const auto db = dir.file("kb.db");
  writeFile(dir.file("chain.rules"),
            "@prefix ex: <http://ex.org/>.\n"
            "[r: (?x ex:next ?y) makeSkolem(?z, ?y) -> (?y ex:next ?z)]\n");
  knowledge::KnowledgeBase base(db, {.reasoning = {.maxDerived = 1000}});
  add(base, ex("a"), ex("p"), ex("b"));
  base.addRuleFile(dir.file("chain.rules"));
  const auto terms = base.store().dictionary().size();
  const auto before = ntriples(base.store());
  EXPECT_THROW(add(base, ex("s"), ex("next"), ex("t")), reasoner::DerivationLimitExceeded);
  EXPECT_EQ(ntriples(base.store()), before);
  EXPECT_EQ(base.store().dictionary().size(), terms);
  knowledge::KnowledgeBase reopened(db);
  EXPECT_EQ(ntriples(reopened.store()), before);
  // The memory limit likewise (this process holds more than 1 MB already).
  knowledge::KnowledgeBase small(db, {.reasoning = {.maxDerived = 1000, .memoryLimitMB = 1}});
  EXPECT_THROW(small.addRuleFile(dir.file("chain.rules")), base::InputError);  // loaded already
  EXPECT_THROW(add(small, ex("u"), ex("next"), ex("v")), reasoner::MemoryLimitExceeded);
  EXPECT_EQ(ntriples(small.store()), before);
  knowledge::KnowledgeBase third(db);
  EXPECT_EQ(ntriples(third.store()), before);
}

// Several processes load, add and remove at random on one database while another reads it:
// afterwards the database holds exactly the serial replay of every committed change, in the
// order the revisions say, with the rules' closure; no reader ever failed.
TEST(KnowledgeBase, SeveralProcessesOnOneDatabaseEqualTheSerialReplay) {
  TempDir dir;
  const auto db = dir.file("kb.db");
  writeFile(dir.file("t.rules"), kTransitive);
  { knowledge::KnowledgeBase(db).addRuleFile(dir.file("t.rules")); }
  constexpr int kWriters = 4;
  std::vector<pid_t> pids;
  for (int w = 0; w <= kWriters; ++w) {
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string seed = std::to_string(w + 1), log = dir.file("log" + seed);
      if (w == kWriters)
        ::execl(ONTOPLAN_KB_WORKER, ONTOPLAN_KB_WORKER, db.c_str(), dir.file("t.rules").c_str(),
                log.c_str(), seed.c_str(), "3", "reader", nullptr);
      else
        ::execl(ONTOPLAN_KB_WORKER, ONTOPLAN_KB_WORKER, db.c_str(), dir.file("t.rules").c_str(),
                log.c_str(), seed.c_str(), "3", nullptr);
      ::_exit(127);
    }
    pids.push_back(pid);
  }
  for (auto pid : pids) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a worker failed";
  }
  // Every committed change, in the order it took hold: by the revision it started from, a
  // change that changed nothing before the one that moved the database on from there.
  struct Logged {
    kb::Revision before, after;
    bool add;
    std::vector<std::array<kb::Term, 3>> triples;
  };
  std::vector<Logged> changes;
  for (int w = 1; w <= kWriters; ++w) {
    std::ifstream in(dir.file("log" + std::to_string(w)));
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream row(line);
      Logged l;
      std::string kind;
      row >> l.before >> l.after >> kind;
      l.add = kind == "add";
      std::string s, p, o;
      auto iri = [](const std::string& t) { return kb::Term::iri(t.substr(1, t.size() - 2)); };
      while (row >> s >> p >> o) l.triples.push_back({iri(s), iri(p), iri(o)});
      changes.push_back(std::move(l));
    }
  }
  ASSERT_GT(changes.size(), 40u);
  std::sort(changes.begin(), changes.end(), [](const Logged& x, const Logged& y) {
    return std::pair(x.before, x.after) < std::pair(y.before, y.after);
  });
  knowledge::KnowledgeBase replay(":memory:");
  replay.addRuleFile(dir.file("t.rules"));
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const auto& c = changes[i];
    if (i > 0 && c.before != changes[i - 1].after && c.before != changes[i - 1].before)
      ADD_FAILURE() << "a gap in the revisions before change " << i << " (" << c.before << ")";
    replay.change([&](kb::Store& s) {
      auto tx = s.begin();
      for (const auto& t : c.triples) {
        if (c.add) {
          tx.add(t[0], t[1], t[2]);
          continue;
        }
        kb::Triple id{s.lookup(t[0]), s.lookup(t[1]), s.lookup(t[2])};
        if (id.s != kb::kNoTerm && id.p != kb::kNoTerm && id.o != kb::kNoTerm && s.isAsserted(id))
          tx.remove(id);
      }
      tx.commit();
    });
  }
  knowledge::KnowledgeBase result(db);
  EXPECT_EQ(ntriples(result.store(), kb::Graph::Asserted),
            ntriples(replay.store(), kb::Graph::Asserted));
  EXPECT_EQ(ntriples(result.store(), kb::Graph::Derived),
            ntriples(replay.store(), kb::Graph::Derived));
  std::printf("%zu changes by %d processes replayed; %zu asserted, %zu derived triples\n",
              changes.size(), kWriters, result.store().graph(kb::Graph::Asserted).size(),
              result.store().graph(kb::Graph::Derived).size());
}

// kill -9 in the middle of changes with rules (additions, and removals that take away what they
// supported): the database always holds asserted triples and
// exactly their closure (never a fact without its consequences, nor a consequence whose
// support is gone), and every acknowledged change.
TEST(KnowledgeBase, AKilledWriterLeavesTheFactsAndExactlyTheirClosure) {
  TempDir dir;
  const auto db = dir.file("kb.db");
  writeFile(dir.file("reach.rules"),
            "@prefix ex: <http://ex.org/>.\n[r1: (?a ex:next ?b) -> (?a ex:reaches ?b)]\n"
            "[r2: (?a ex:reaches ?b) (?b ex:next ?c) -> (?a ex:reaches ?c)]\n"
            "[r3: (?a rdf:type ex:Node) (?a ex:reaches ?b) -> (?b rdf:type ex:Reached)]\n");
  { knowledge::KnowledgeBase(db).addRuleFile(dir.file("reach.rules")); }
  std::mt19937 rng(11);
  kb::Revision acknowledged = 0;
  for (int round = 0; round < 10; ++round) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::dup2(fds[1], 1);
      ::close(fds[0]);
      ::close(fds[1]);
      ::execl(ONTOPLAN_KB_KILL_WRITER, ONTOPLAN_KB_KILL_WRITER, db.c_str(), nullptr);
      ::_exit(127);
    }
    ::close(fds[1]);
    FILE* in = ::fdopen(fds[0], "r");
    char line[64];
    const int wanted = 1 + static_cast<int>(rng() % 20);
    for (int i = 0; i < wanted && std::fgets(line, sizeof line, in); ++i)
      acknowledged = std::max<kb::Revision>(acknowledged, std::stoull(line));
    ::usleep(static_cast<useconds_t>(rng() % 4000));
    ::kill(pid, SIGKILL);
    while (std::fgets(line, sizeof line, in))
      acknowledged = std::max<kb::Revision>(acknowledged, std::stoull(line));
    std::fclose(in);
    int status = 0;
    ::waitpid(pid, &status, 0);
    knowledge::KnowledgeBase reopened(db);
    ASSERT_GE(reopened.store().revision(), acknowledged) << "round " << round;
    // The derived graph recomputed from the asserted one by the same rules.
    knowledge::KnowledgeBase recomputed(":memory:");
    recomputed.change([&](kb::Store& s) {
      kb::RdfLoader loader(s);
      loader.addText(ntriples(reopened.store(), kb::Graph::Asserted), kb::RdfSyntax::NTriples);
      loader.commit();
    });
    recomputed.addRuleFile(dir.file("reach.rules"));
    ASSERT_EQ(ntriples(reopened.store(), kb::Graph::Derived),
              ntriples(recomputed.store(), kb::Graph::Derived))
        << "round " << round;
    acknowledged = reopened.store().revision();
  }
  EXPECT_GT(acknowledged, 10u);
}
