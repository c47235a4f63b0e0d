#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/sqlite_store.hpp"

using namespace ontoplan::kb;
namespace fs = std::filesystem;

namespace {

struct TempDb {
  fs::path path;
  TempDb() {
    path = fs::temp_directory_path() / ("ontoplan-test-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter++) + ".db");
    clean();
  }
  ~TempDb() { clean(); }
  void clean() {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  }
  static inline int counter = 0;
};

std::string sortedNTriples(const Store& s) {
  std::ostringstream out;
  writeNTriples(s, out);
  return out.str();
}

}  // namespace

TEST(SqliteStore, ReopenGivesTheIdenticalStore) {
  TempDb db;
  std::string before;
  std::vector<Triple> ids;
  {
    Store store;
    SqliteStore persisted(db.path.string(), store);
    loadFile(store, std::string(ONTOPLAN_TEST_DATA) + "/roundtrip.ttl");
    loadFile(store, std::string(ONTOPLAN_EXAMPLES) + "/site.ttl");
    auto tx = store.begin();
    tx.remove(Term::iri("http://ex.org/pillar1"), Term::iri("http://ex.org/radius"),
              Term::decimal(0.5));
    tx.add({store.intern(Term::iri("http://ex.org/pillar1")),
            store.intern(Term::iri("http://ex.org/d")), store.intern(Term::integer(1))},
           Graph::Derived);
    tx.commit();
    before = sortedNTriples(store);
    ids = store.triples();
    EXPECT_EQ(store.revision(), 3u);
  }
  Store again;
  SqliteStore reopened(db.path.string(), again);
  EXPECT_EQ(again.revision(), 3u);
  EXPECT_EQ(again.triples(), ids);  // same ids too
  EXPECT_EQ(again.triples(Graph::Derived).size(), 1u);
  EXPECT_EQ(sortedNTriples(again), before);
  EXPECT_EQ(*again.prefixes().get("sp"), "http://ex.org/sparql-style#");
  // Keeps working after reopening.
  auto tx = again.begin();
  tx.add(Term::iri("http://ex.org/new"), Term::iri("http://ex.org/p"), Term::literal("v"));
  tx.commit();
  EXPECT_EQ(again.revision(), 4u);
}

// The commits of a group reach the disk together: a reader opening the file while the group is
// open sees the store as it was before it (a nested group writes nothing of its own); once the
// outer group closes, the file holds every commit, and reopens as the identical store.
TEST(SqliteStore, ACommitGroupReachesTheDiskAsOne) {
  TempDb db;
  Store store;
  SqliteStore disk(db.path.string(), store);
  auto iri = [](int i) { return Term::iri("http://ex.org/n" + std::to_string(i)); };
  auto commit = [&](int i, bool add) {
    auto tx = store.begin();
    if (add)
      tx.add(iri(i), iri(100), iri(101));
    else
      tx.remove(iri(i), iri(100), iri(101));
    tx.commit();
  };
  auto onDisk = [&] {
    Store other;
    SqliteStore reader(db.path.string(), other);
    return std::pair<std::size_t, Revision>{other.size(), other.revision()};
  };
  commit(0, true);
  using Seen = std::pair<std::size_t, Revision>;
  {
    CommitGroup group(store);
    for (int i = 1; i <= 3; ++i) commit(i, true);
    EXPECT_EQ(store.size(), 4u);  // applied in memory one by one
    EXPECT_EQ(store.revision(), 4u);
    EXPECT_EQ(onDisk(), (Seen{1, 1}));
    {
      CommitGroup inner(store);
      commit(0, false);
      inner.close();
    }
    EXPECT_EQ(onDisk(), (Seen{1, 1}));
    group.close();
  }
  EXPECT_EQ(onDisk(), (Seen{3, 5}));
  commit(4, true);  // after the group, each commit is written by itself again
  EXPECT_EQ(onDisk(), (Seen{4, 6}));
  Store again;
  SqliteStore reopened(db.path.string(), again);
  EXPECT_EQ(sortedNTriples(again), sortedNTriples(store));
}

// A store on disk that goes away inside a group writes what the group committed so far: the
// file never lags behind what the store in memory was told.
TEST(SqliteStore, ClosingTheDatabaseInsideAGroupWritesIt) {
  TempDb db;
  Store store;
  {
    auto disk = std::make_unique<SqliteStore>(db.path.string(), store);
    CommitGroup group(store);
    auto tx = store.begin();
    tx.add(Term::iri("http://ex.org/a"), Term::iri("http://ex.org/p"), Term::literal("v"));
    tx.commit();
    disk.reset();
    group.close();
  }
  Store again;
  SqliteStore reopened(db.path.string(), again);
  EXPECT_EQ(again.size(), 1u);
  EXPECT_EQ(again.revision(), 1u);
}

TEST(SqliteStore, APrefixOnlyChangeIsCommittedAndPersisted) {
  TempDb db;
  {
    Store store;
    SqliteStore persisted(db.path.string(), store);
    RdfLoader a(store);
    a.addText("@prefix ex: <http://ex.org/> . ex:a ex:p ex:b .", RdfSyntax::Turtle, "a.ttl");
    a.commit();
    RdfLoader b(store);  // the same triple, one new prefix
    b.addText(
        "@prefix other: <http://other.org/> . <http://ex.org/a> <http://ex.org/p> "
        "<http://ex.org/b> .",
        RdfSyntax::Turtle, "b.ttl");
    auto ev = b.commit();
    EXPECT_TRUE(ev.added.empty());
    ASSERT_NE(ev.prefixes, nullptr);
    EXPECT_EQ(store.revision(), 2u);
  }
  Store again;
  SqliteStore reopened(db.path.string(), again);
  EXPECT_EQ(*again.prefixes().get("other"), "http://other.org/");
  EXPECT_EQ(*again.prefixes().get("ex"), "http://ex.org/");
  EXPECT_EQ(*again.prefixes().get("rdf"), "http://www.w3.org/1999/02/22-rdf-syntax-ns#");
}

TEST(SqliteStore, ReadableViewShowsTerms) {
  TempDb db;
  {
    Store store;
    SqliteStore persisted(db.path.string(), store);
    auto tx = store.begin();
    tx.add(Term::iri("http://ex.org/a"), Term::iri("http://ex.org/p"),
           Term::langLiteral("x", "en"));
    tx.commit();
  }
  std::string cmd =
      "sqlite3 " + db.path.string() + " 'SELECT subject, predicate, object FROM triples_text'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512] = {};
  std::string out;
  while (fgets(buf, sizeof buf, p)) out += buf;
  int rc = pclose(p);
  if (rc != 0) GTEST_SKIP() << "sqlite3 command not available";
  EXPECT_EQ(out, "<http://ex.org/a>|<http://ex.org/p>|\"x\"@en\n");
}

TEST(SqliteStore, RejectsANonEmptyStoreAndABadFile) {
  TempDb db;
  Store store;
  auto tx = store.begin();
  tx.add(Term::iri("http://ex.org/a"), Term::iri("http://ex.org/p"), Term::iri("http://ex.org/b"));
  tx.commit();
  EXPECT_THROW(SqliteStore(db.path.string(), store), std::logic_error);
  {
    FILE* f = std::fopen(db.path.string().c_str(), "wb");
    std::fputs("this is not a database, just text that is long enough to fill a header ......", f);
    std::fclose(f);
  }
  Store fresh;
  EXPECT_THROW(SqliteStore(db.path.string(), fresh), std::runtime_error);
  Store other;
  EXPECT_THROW(SqliteStore("/nonexistent-dir/x.db", other), std::runtime_error);
}

// A real kill -9 of a writing process, many times: after each reopen every acknowledged commit
// is there and the content is exactly that of one revision (no partial transaction).
TEST(SqliteStore, KilledWriterLosesNoCommitAndLeavesNoPartialOne) {
  TempDb db;
  std::mt19937 rng(5);
  Revision acknowledged = 0;
  for (int round = 0; round < 12; ++round) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::dup2(fds[1], 1);
      ::close(fds[0]);
      ::close(fds[1]);
      ::execl(ONTOPLAN_CRASH_WRITER, ONTOPLAN_CRASH_WRITER, db.path.c_str(), nullptr);
      ::_exit(127);
    }
    ::close(fds[1]);
    FILE* in = ::fdopen(fds[0], "r");
    int wanted = 1 + static_cast<int>(rng() % 30);
    char line[64];
    for (int i = 0; i < wanted && std::fgets(line, sizeof line, in); ++i)
      acknowledged = std::max<Revision>(acknowledged, std::stoull(line));
    // Kill at a random moment after the last acknowledgement, usually mid-transaction.
    ::usleep(static_cast<useconds_t>(rng() % 3000));
    ::kill(pid, SIGKILL);
    while (std::fgets(line, sizeof line, in))
      acknowledged = std::max<Revision>(acknowledged, std::stoull(line));
    std::fclose(in);
    int status = 0;
    ::waitpid(pid, &status, 0);

    Store store;
    SqliteStore reopened(db.path.string(), store);
    Revision r = store.revision();
    ASSERT_GE(r, acknowledged) << "round " << round << ": a committed transaction was lost";
    ASSERT_LE(r, acknowledged + 1) << "round " << round;
    // Exactly batches r-2..r, 40 triples each, nothing else.
    std::set<Revision> batches;
    auto c = store.match({});
    Triple t;
    std::size_t n = 0;
    while (c.next(t)) {
      ++n;
      batches.insert(static_cast<Revision>(store.dictionary().number(t.o)->integer));
    }
    std::set<Revision> expected;
    for (Revision b = r > 2 ? r - 2 : 1; b <= r && r > 0; ++b) expected.insert(b);
    ASSERT_EQ(batches, expected) << "round " << round;
    ASSERT_EQ(n, expected.size() * 40) << "round " << round;
    acknowledged = r;
  }
  EXPECT_GT(acknowledged, 12u);
}
