// Jena's rule language features (builtins, functors, backward rules, @include of files and of
// the built-in RDFS and OWL sets) against the closures Apache Jena 4.5.0 computed for the same
// files (tests/data/jena/features, bench/jena/make_feature_goldens.sh), and the places where
// ontoplan reads Jena's syntax differently on purpose (README, "Jena rule files").
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"

using namespace ontoplan;

namespace {

const std::string kCases = std::string(ONTOPLAN_TEST_DATA) + "/jena/features/";
const std::string kEx = "http://example.org/#";
const std::string kRdfsNs = std::string(kb::vocab::kRdfs);

// A triple as text, blank nodes unnamed and numbers by value (Jena writes xsd:int).
struct Text {
  std::string s, p, o;
  std::string line() const { return s + " " + p + " " + o; }
};

std::string canonicalTerm(const kb::Dictionary& dict, kb::TermId id) {
  if (dict.kind(id) == kb::TermKind::Blank) return "_:";
  if (dict.kind(id) == kb::TermKind::Literal)
    if (auto n = dict.number(id)) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "num:%.9g", n->asDouble());
      return buf;
    }
  return dict.toNTriples(id);
}

// The derived graph as text; functor-valued triples and the internal ones of the list head
// actions (predicates in ontoplan's namespace) left out: Jena does not show them.
std::vector<Text> derivedOf(const kb::Store& store) {
  std::vector<Text> out;
  const auto& d = store.dictionary();
  for (const auto& t : store.triples(kb::Graph::Derived)) {
    if (d.kind(t.o) == kb::TermKind::Literal && d.datatype(t.o) == kb::vocab::kFunctor) continue;
    if (d.value(t.p).rfind("http://ontoplan.org/ns#", 0) == 0) continue;
    out.push_back({canonicalTerm(d, t.s), canonicalTerm(d, t.p), canonicalTerm(d, t.o)});
  }
  return out;
}

std::vector<Text> closureOf(const std::string& rules, const std::string& data) {
  kb::Store store;
  kb::loadFile(store, kCases + data);
  reasoner::Reasoner r(store, rules::parseRuleFile(kCases + rules));
  r.materialize();
  return derivedOf(store);
}

std::vector<Text> goldenOf(const std::string& name) {
  kb::Store store;
  kb::loadFile(store, kCases + name);
  std::vector<Text> out;
  const auto& d = store.dictionary();
  for (const auto& t : store.triples())
    out.push_back({canonicalTerm(d, t.s), canonicalTerm(d, t.p), canonicalTerm(d, t.o)});
  return out;
}

std::map<std::string, int> countOf(const std::vector<Text>& g) {
  std::map<std::string, int> out;
  for (const auto& t : g) ++out[t.line()];
  return out;
}

// Whether an extra triple of ontoplan's is one that RDFS entails and that Jena's hybrid engine
// leaves out because its forward rules do not see its backward conclusions: a class is its own
// subclass and a subclass of rdfs:Resource, a property its own subproperty.
bool reflexiveSchemaTriple(const Text& t) {
  if (t.p == "<" + kRdfsNs + "subClassOf>") return t.s == t.o || t.o == "<" + kRdfsNs + "Resource>";
  if (t.p == "<" + kRdfsNs + "subPropertyOf>") return t.s == t.o;
  return false;
}

struct Case {
  std::string rules, data;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.rules << ".rules on " << c.data;
}
class JenaFeature : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(JenaFeature, DerivesWhatJenaDerives) {
  const auto& c = GetParam();
  auto ours = countOf(closureOf(c.rules + ".rules", c.data));
  auto jena = countOf(goldenOf(c.rules + ".jena.nt"));
  ASSERT_GT(jena.size(), 5u);
  for (const auto& [t, n] : jena) EXPECT_EQ(ours.count(t) ? ours[t] : 0, n) << "Jena has: " << t;
  for (const auto& [t, n] : ours) EXPECT_TRUE(jena.count(t)) << "only ontoplan has: " << t;
}

INSTANTIATE_TEST_SUITE_P(Files, JenaFeature,
                         ::testing::Values(Case{"builtins", "builtins.ttl"},
                                           Case{"functors", "functors.ttl"},
                                           Case{"backward", "family.ttl"},
                                           Case{"include_file", "family.ttl"},
                                           Case{"list_actions", "list_actions.ttl"}),
                         [](const auto& info) { return info.param.rules; });

TEST(JenaIncludes, RdfsIsJenasClosurePlusTheReflexiveTriplesItsForwardRulesDoNotSee) {
  auto ours = closureOf("rdfs.rules", "rdfs.ttl");
  auto jena = countOf(goldenOf("rdfs.jena.nt"));
  auto have = countOf(ours);
  for (const auto& [t, n] : jena) EXPECT_TRUE(have.count(t)) << "Jena has: " << t;
  int extra = 0;
  for (const auto& t : ours)
    if (!jena.count(t.line())) {
      ++extra;
      EXPECT_TRUE(reflexiveSchemaTriple(t)) << "only ontoplan has: " << t.line();
    }
  EXPECT_GT(extra, 0);  // ex:Dog rdfs:subClassOf ex:Dog, which Jena's hybrid engine misses
  EXPECT_TRUE(have.count("<" + kEx + "Dog> <" + kRdfsNs + "subClassOf> <" + kEx + "Dog>"));
}

TEST(JenaIncludes, OwlMicroAgreesWithJenaOnTheIndividuals) {
  // What the individuals of the data are and how they relate (rdf:type with a class of the
  // data, and the data's own properties); the schema-level triples Jena's OWL set adds about
  // the OWL and XSD vocabularies are not covered (README).
  auto aboutIndividuals = [](const std::vector<Text>& g) {
    std::map<std::string, int> out;
    for (const auto& t : g) {
      bool exPredicate = t.p.rfind("<" + kEx, 0) == 0;
      bool exType =
          t.p == "<" + std::string(kb::vocab::kRdfType) + ">" && t.o.rfind("<" + kEx, 0) == 0;
      if (exPredicate || exType) ++out[t.line()];
    }
    return out;
  };
  auto ours = aboutIndividuals(closureOf("owl.rules", "owl.ttl"));
  auto jena = aboutIndividuals(goldenOf("owl.jena.nt"));
  ASSERT_GT(jena.size(), 8u);
  EXPECT_EQ(ours, jena);
  // Among them: transitivity, inverse, symmetry, equivalent property and class, hasValue and
  // someValuesFrom.
  for (const char* t :
       {"<http://example.org/#auv1> <http://example.org/#hasPart> "
        "<http://example.org/#gripper>",
        "<http://example.org/#gripper> <http://example.org/#partOf> "
        "<http://example.org/#arm>",
        "<http://example.org/#pillar1> <http://example.org/#near> "
        "<http://example.org/#auv1>",
        "<http://example.org/#auv1> <http://example.org/#illuminates> "
        "<http://example.org/#pillar1>",
        "<http://example.org/#auv1> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> "
        "<http://example.org/#Robot>",
        "<http://example.org/#buoy> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> "
        "<http://example.org/#Red>",
        "<http://example.org/#pillar1> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> "
        "<http://example.org/#Lit>"})
    EXPECT_TRUE(ours.count(t)) << t;
}

TEST(JenaIncludes, NamesAreCaseInsensitiveAndEachSetIsReadOnce) {
  auto rs =
      rules::parseRuleText("@include <rdfs>.\n@include <OWL>.\n@include <owlmicro>.\n", "x.rules");
  std::size_t owlFiles = 0, rdfsFiles = 0;
  for (const auto& f : rs.files) {
    owlFiles += f == "<OWL>";
    rdfsFiles += f == "<RDFS>";
  }
  EXPECT_EQ(owlFiles, 1u);
  EXPECT_EQ(rdfsFiles, 1u);
  auto rdfsOnly = rules::parseRuleText("@include <RDFS>.\n", "y.rules");
  EXPECT_GT(rs.rules.size(), rdfsOnly.rules.size());
}

namespace {

void loadTurtle(kb::Store& store, const std::string& turtle) {
  kb::RdfLoader loader(store);
  loader.addText(turtle, kb::RdfSyntax::Turtle, "data.ttl");
  loader.commit();
}

std::string derivedText(const std::string& rulesText, const std::string& turtle) {
  kb::Store store;
  loadTurtle(store, turtle);
  reasoner::Reasoner r(store, rules::parseRuleText(rulesText, "t.rules"));
  r.materialize();
  std::string out;
  for (const auto& t : store.triples(kb::Graph::Derived))
    out += store.dictionary().toNTriples(t.s) + " " + store.dictionary().toNTriples(t.p) + " " +
           store.dictionary().toNTriples(t.o) + "\n";
  return out;
}

}  // namespace

TEST(JenaDifferences, BareTrueAndFalseAreBooleans) {
  // Jena 4.5 reads the bare words as the relative IRIs <true> and <false>, which then never
  // match Turtle's booleans; ontoplan reads them as xsd:boolean literals.
  auto out = derivedText(
      "@prefix ex: <http://example.org/#>.\n[r: (?a ex:flag true) -> (?a ex:on false)]\n",
      "@prefix ex: <http://example.org/#>. ex:a ex:flag true . ex:b ex:flag false .");
  EXPECT_EQ(out,
            "<http://example.org/#a> <http://example.org/#on> "
            "\"false\"^^<http://www.w3.org/2001/XMLSchema#boolean>\n");
}

TEST(JenaDifferences, AFunctorPatternMatchesItsOwnNameAndArityOnly) {
  // Jena 4.5's forward engine lets g(?c) and f(?c) match f(?b, 'x'); ontoplan does not.
  auto out = derivedText(
      "@prefix ex: <http://example.org/#>.\n"
      "[b: (?a ex:p ?b) -> (?a ex:q f(?b, 'x'))]\n"
      "[n: (?a ex:q g(?c, ?d)) -> (?a ex:wrongName ?c)]\n"
      "[k: (?a ex:q f(?c)) -> (?a ex:wrongArity ?c)]\n"
      "[y: (?a ex:q f(?c, 'x')) -> (?a ex:right ?c)]\n",
      "@prefix ex: <http://example.org/#>. ex:a ex:p ex:b .");
  EXPECT_EQ(out.find("wrong"), std::string::npos) << out;
  EXPECT_NE(out.find("<http://example.org/#a> <http://example.org/#right> <http://example.org/#b>"),
            std::string::npos)
      << out;
}

TEST(JenaBuiltins, StrlenCountsCharactersNotBytes) {
  // Not in Jena 4.5: computed here by hand ("Zoë" is 3 characters, 4 bytes).
  auto out = derivedText(
      "@prefix ex: <http://example.org/#>.\n[r: (?a ex:name ?n) strlen(?n, ?k) -> (?a ex:len "
      "?k)]\n",
      "@prefix ex: <http://example.org/#>. ex:a ex:name \"Zo\u00eb\" .");
  EXPECT_EQ(out,
            "<http://example.org/#a> <http://example.org/#len> "
            "\"3\"^^<http://www.w3.org/2001/XMLSchema#integer>\n");
}

TEST(JenaBuiltins, RefusedBuiltinsSayWhyWithTheirPosition) {
  for (const char* name : {"remove(0)", "drop(0)", "hide(ex:p)"}) {
    std::string text =
        "@prefix ex: <http://example.org/#>.\n[r: (?a ex:p ?l) -> " + std::string(name) + "]\n";
    try {
      rules::parseRuleText(text, "t.rules");
      ADD_FAILURE() << name << " was accepted";
    } catch (const base::InputError& e) {
      std::string msg = e.diagnostics().front().format();
      EXPECT_EQ(msg.rfind("t.rules:2:21: Jena's builtin ", 0), 0u) << msg;
      EXPECT_NE(msg.find("is refused: "), std::string::npos) << msg;
    }
  }
}

namespace {

// Loads a two-member list, cuts it after its first member, and checks that the derived graph
// the reasoner maintained equals the closure recomputed from scratch; returns it.
std::set<std::string> derivedAfterCuttingTheList(const std::string& rulesText) {
  kb::Store store;
  loadTurtle(store, "@prefix ex: <http://example.org/#>. ex:a ex:tags (ex:red ex:blue) .");
  reasoner::Reasoner r(store, rules::parseRuleText(rulesText, "t.rules"));
  r.materialize();
  r.attach();
  auto& d = store.dictionary();
  auto iri = [&](const std::string& s) { return d.internIri(s); };
  kb::TermId head = kb::kNoTerm;
  for (const auto& t : store.triples(kb::Graph::Asserted))
    if (t.p == iri(kEx + "tags")) head = t.o;
  kb::TermId rest = iri(std::string(kb::vocab::kRdfRest)),
             nil = iri(std::string(kb::vocab::kRdfNil));
  kb::TermId second = kb::kNoTerm;
  for (const auto& t : store.triples(kb::Graph::Asserted))
    if (t.s == head && t.p == rest) second = t.o;
  {
    auto tx = store.begin();
    tx.remove({head, rest, second}, kb::Graph::Asserted);
    tx.add({head, rest, nil}, kb::Graph::Asserted);
    tx.commit();
  }
  kb::Store fresh;
  {
    auto tx = fresh.begin();
    for (const auto& t : store.triples(kb::Graph::Asserted))
      tx.add({fresh.dictionary().intern(d.term(t.s)), fresh.dictionary().intern(d.term(t.p)),
              fresh.dictionary().intern(d.term(t.o))},
             kb::Graph::Asserted);
    tx.commit();
  }
  reasoner::Reasoner again(fresh, rules::parseRuleText(rulesText, "t.rules"));
  again.materialize();
  auto text = [](const kb::Store& st) {
    std::set<std::string> out;
    const auto& dd = st.dictionary();
    for (const auto& t : st.triples(kb::Graph::Derived))
      out.insert(dd.toNTriples(t.s) + dd.toNTriples(t.p) + dd.toNTriples(t.o));
    return out;
  };
  EXPECT_EQ(text(store), text(fresh));
  return text(store);
}

}  // namespace

TEST(JenaBuiltins, ListRulesFollowChangesToTheListsAsARecomputationWould) {
  // listLength reads rdf:first/rdf:rest beyond its rule's atoms.
  auto derived = derivedAfterCuttingTheList(
      "@prefix ex: <http://example.org/#>.\n"
      "[len: (?x ex:tags ?l) listLength(?l, ?n) -> (?x ex:count ?n)]\n"
      "[red: (?x ex:tags ?l) listContains(?l, ex:red) -> (?x rdf:type ex:Red)]\n");
  EXPECT_EQ(derived.count("<http://example.org/#a><http://example.org/#count>\"1\"^^<http://"
                          "www.w3.org/2001/XMLSchema#integer>"),
            1u);
}

TEST(JenaBuiltins, ListHeadActionsFollowChangesToTheLists) {
  // listMapAsObject's helper rules are ordinary rules: DRed takes ex:blue away with the cell.
  auto derived = derivedAfterCuttingTheList(
      "@prefix ex: <http://example.org/#>.\n"
      "[m: (?x ex:tags ?l) -> listMapAsObject(?x, ex:tag, ?l)]\n");
  EXPECT_EQ(
      derived.count("<http://example.org/#a><http://example.org/#tag><http://example.org/#red>"),
      1u);
  EXPECT_EQ(
      derived.count("<http://example.org/#a><http://example.org/#tag><http://example.org/#blue>"),
      0u);
}

TEST(JenaIncludes, JenasOwnRdfsRuleFileLoadsUnchanged) {
  // Jena's hybrid RDFS rules (etc/rdfs-fb.rules in Debian's jena-core.jar: axioms, tableAll,
  // forward rules whose heads are backward rules), read from the jar when it is installed.
  const std::string jar = "/usr/share/java/jena-core.jar";
  if (!std::filesystem::exists(jar) || std::system("command -v unzip > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "needs " << jar << " and unzip (libapache-jena-java, as bench/jena does)";
  auto dir =
      std::filesystem::temp_directory_path() / ("ontoplan-jena-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string cmd = "unzip -qo " + jar + " etc/rdfs-fb.rules -d " + dir.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  kb::Store store;
  kb::loadFile(store, kCases + "rdfs.ttl");
  reasoner::Reasoner r(store, rules::parseRuleFile((dir / "etc" / "rdfs-fb.rules").string()));
  r.materialize();
  std::filesystem::remove_all(dir);
  auto ours = derivedOf(store);
  auto have = countOf(ours);
  for (const auto& [t, n] : countOf(goldenOf("rdfs.jena.nt")))
    EXPECT_TRUE(have.count(t)) << "Jena has: " << t;
  auto jena = countOf(goldenOf("rdfs.jena.nt"));
  for (const auto& t : ours) {
    if (jena.count(t.line())) continue;
    EXPECT_TRUE(reflexiveSchemaTriple(t)) << "only ontoplan has: " << t.line();
  }
}
