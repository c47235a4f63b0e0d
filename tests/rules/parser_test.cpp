#include <gtest/gtest.h>

#include "ontoplan/rules/parser.hpp"
#include "ontoplan/rules/strata.hpp"

using namespace ontoplan;

namespace {
const std::string kDir = std::string(ONTOPLAN_TEST_DATA) + "/rules";
}

TEST(RuleParser, EveryFormParses) {
  auto rs = rules::parseRuleFile(kDir + "/main.rules");
  ASSERT_EQ(rs.rules.size(), 5u);
  EXPECT_EQ(rs.rules[0].name, "inc-rule");  // the include comes first
  EXPECT_EQ(rs.rules[1].name, "named-rule.1");
  EXPECT_EQ(rs.rules[1].pos.line, 5u);
  EXPECT_EQ(rs.rules[1].pos.column, 1u);
  EXPECT_EQ(rs.rules[1].body.size(), 2u);
  EXPECT_EQ(rs.rules[1].body[0].p.constant.value, "http://ex.org/p");
  const auto& r2 = rs.rules[2];
  EXPECT_EQ(r2.name, "");
  ASSERT_EQ(r2.body.size(), 3u);
  EXPECT_EQ(r2.body[0].o.constant, kb::Term::literal("text"));
  EXPECT_EQ(r2.body[1].o.constant, kb::Term::langLiteral("double", "en"));
  EXPECT_EQ(r2.body[2].builtin, "lessThan");
  EXPECT_EQ(r2.body[2].args[1].constant,
            kb::Term::literal("2.5", "http://www.w3.org/2001/XMLSchema#decimal"));
  EXPECT_EQ(rs.rules[3].head[0].p.constant.value, "http://ex.org/linkedFrom");  // unbracketed
  EXPECT_EQ(rs.rules[4].body[0].o.constant,
            kb::Term::literal("1.5", "http://www.w3.org/2001/XMLSchema#double"));
  EXPECT_EQ(rs.files.size(), 2u);
}

TEST(RuleParser, EveryErrorKindWithItsPosition) {
  try {
    rules::parseRuleFile(kDir + "/errors.rules");
    FAIL();
  } catch (const base::InputError& e) {
    std::vector<std::string> got;
    for (const auto& d : e.diagnostics()) got.push_back(d.format());
    std::string f = kDir + "/errors.rules";
    std::vector<std::string> want = {
        f + ":7:18: expected ')'",
        f + ":5:10: unknown prefix 'zz:'",
        f + ":3:31: unbound head variable ?c in rule 'r1'",
        f + ":4:19: lessThan takes 2 arguments, got 1",
        f + ":6:19: unknown builtin 'frobnicate'",
        f + ":11:22: Jena's builtin remove is refused: deletes facts when a rule fires: "
            "ontoplan's derived graph is a function of the asserted one, the same whatever the "
            "order rules fire in; retract the fact instead",
        f + ":12:43: variable ?d is used by lessThan but no clause of the body binds it",
        f + ":10:19: negation is not stratifiable: the noValue of rule 'r7' depends on its own "
            "conclusions",
    };
    EXPECT_EQ(got, want);
  }
}

TEST(RuleParser, CyclicIncludeIsAnError) {
  try {
    rules::parseRuleFile(kDir + "/cycle_a.rules");
    FAIL();
  } catch (const base::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_NE(e.diagnostics()[0].message.find("cyclic @include"), std::string::npos);
    EXPECT_EQ(e.diagnostics()[0].line, 1u);
  }
}

TEST(RuleParser, MissingIncludeAndEmptyAndGarbage) {
  EXPECT_THROW(rules::parseRuleText("@include <nope.rules>.", "x.rules"), base::InputError);
  EXPECT_TRUE(rules::parseRuleText("", "empty.rules").rules.empty());
  EXPECT_TRUE(rules::parseRuleText("# only a comment\n", "c.rules").rules.empty());
  EXPECT_THROW(rules::parseRuleText("\x7f"
                                    "ELF\x01\x02 garbage ]]] [[[",
                                    "bin.rules"),
               base::InputError);
  EXPECT_THROW(rules::parseRuleText("[r: (?a <http://p> ?b) -> (?a <http://q> ?b)", "t.rules"),
               base::InputError);
}

TEST(Stratification, NegationRunsAfterWhatItNegates) {
  auto rs = rules::parseRuleText(R"(
@prefix ex: <http://ex.org/>.
[base: (?x ex:a ?y) -> (?x ex:b ?y)]
[neg: (?x ex:a ?y) noValue(?x ex:b ?y) -> (?x ex:c ?y)]
[top: (?x ex:c ?y) noValue(?y ex:c ?x) -> (?x ex:d ?y)]
)",
                                 "s.rules");
  auto st = rules::stratify(rs);
  ASSERT_FALSE(st.cycleThroughRule);
  EXPECT_EQ(st.stratumOfRule, (std::vector<int>{0, 1, 2}));
}

// rdf:type with a constant class is its own relation: negating "is a Pillar" while deriving
// "is a Candidate" stratifies; a rule that reads every type still depends on all of them.
TEST(Stratification, TypesWithAConstantClassAreSeparateRelations) {
  auto rs = rules::parseRuleText(R"(
@prefix ex: <http://ex.org/>.
[pillar: (?x ex:arc ?a) ge(?a, 200) -> (?x rdf:type ex:Pillar)]
[candidate: (?x rdf:type ex:Circle) noValue(?x rdf:type ex:Pillar) -> (?x rdf:type ex:Candidate)]
[anyType: (?x rdf:type ?t) -> (?x ex:typed ?t)]
)",
                                 "s.rules");
  auto st = rules::stratify(rs);
  ASSERT_FALSE(st.cycleThroughRule);
  EXPECT_EQ(st.stratumOfRule, (std::vector<int>{0, 1, 1}));

  EXPECT_THROW(rules::parseRuleText(R"(
@prefix ex: <http://ex.org/>.
[seen: (?x ex:p ?y) noValue(?x ex:done) -> (?x rdf:type ex:Seen)]
[done: (?x rdf:type ?t) -> (?x ex:done 1)]
)",
                                    "s.rules"),
               base::InputError);
}

// A rule file's strings read the escapes Turtle and SPARQL read. (Jena 4.5 keeps the letter of
// every escape but \" \' \\: it reads 'caf\u00e9' as "cafu00e9" and 'a\tb' as "atb", checked
// with Debian's libapache-jena-java; ontoplan reads the characters and refuses unknown ones.)
TEST(RuleParser, StringsReadEveryEscapeAndRefuseUnknownOnes) {
  auto rs = rules::parseRuleText(
      "[r: (?a <http://p> ?b) -> (?a <http://q> 'caf\\u00e9\\tx') (?a <http://r> \"say "
      "\\\"hi\\\"\")]",
      "s.rules");
  ASSERT_EQ(rs.rules.size(), 1u);
  ASSERT_EQ(rs.rules[0].head.size(), 2u);
  EXPECT_EQ(rs.rules[0].head[0].o.constant, kb::Term::literal("caf\xc3\xa9\tx"));
  EXPECT_EQ(rs.rules[0].head[1].o.constant, kb::Term::literal("say \"hi\""));
  try {
    rules::parseRuleText("[r: (?a <http://p> ?b)\n  -> (?a <http://q> 'x\\qy')]", "s.rules");
    FAIL() << "expected an error";
  } catch (const base::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].format().rfind("s.rules:2:23: unknown escape \\q", 0), 0u)
        << e.diagnostics()[0].format();
  }
}
