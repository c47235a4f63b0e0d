// The regex builtin reads Java's syntax and matches the whole text, as Jena's does (Jena calls
// java.util.regex.Matcher.matches); what std::regex got wrong is checked here.
#include "ontoplan/rules/java_regex.hpp"

#include <gtest/gtest.h>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/store.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"

namespace ontoplan::rules {
namespace {

TEST(JavaRegex, InlineFlagsLookBehindAndWholeTextMatching) {
  EXPECT_TRUE(JavaRegex("(?i)ann").matches("ANN"));  // std::regex refused (?i): no match, silently
  EXPECT_FALSE(JavaRegex("(?i)ann").matches("Anna"));  // matches() is the whole text
  EXPECT_FALSE(JavaRegex("ann").matches("joanna"));
  EXPECT_TRUE(JavaRegex(".*ann.*").matches("joanna"));
  EXPECT_TRUE(JavaRegex("(?<=a)b|ab").matches("ab"));
  EXPECT_TRUE(JavaRegex("a++b").matches("aaab"));  // possessive quantifier
  EXPECT_TRUE(JavaRegex("\\p{Lu}\\w+").matches("Pillar"));
  EXPECT_TRUE(JavaRegex("caf.").matches("café"));  // UTF-8 text: é is one character
  EXPECT_TRUE(JavaRegex("...").matches("né1"));
  std::vector<std::string> groups;
  ASSERT_TRUE(JavaRegex("(?i)pillar-([0-9]+)(-x)?").matches("PILLAR-12", &groups));
  EXPECT_EQ(groups, (std::vector<std::string>{"12", ""}));
}

TEST(JavaRegex, AnInvalidPatternSaysWhereAndWhy) {
  try {
    JavaRegex("ab[");
    FAIL();
  } catch (const RegexError& e) {
    EXPECT_EQ(e.offset(), 3u);
    EXPECT_NE(std::string(e.what()).find("missing terminating ]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(JavaRegex("a{2,1}"), RegexError);
  EXPECT_THROW(JavaRegex("(unclosed"), RegexError);
}

TEST(JavaRegex, ARuleWithAnInvalidConstantPatternIsRefusedWithItsPosition) {
  try {
    parseRuleText(
        "[r: (?x <http://ex.org/name> ?n) regex(?n, 'pillar-[') -> (?x <http://ex.org/p> 'y')]\n",
        "bad.rules");
    FAIL();
  } catch (const base::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].format(),
              "bad.rules:1:44: invalid regular expression (at character 8 of the pattern): "
              "missing terminating ] for character class");
  }
}

TEST(JavaRegex, TheBuiltinMatchesAsJenaDoes) {
  kb::Store store;
  auto tx = store.begin();
  const auto ex = [](const char* s) { return kb::Term::iri(std::string("http://ex.org/") + s); };
  tx.add(ex("a"), ex("name"), kb::Term::literal("Ann"));
  tx.add(ex("b"), ex("name"), kb::Term::literal("Anna"));
  tx.add(ex("c"), ex("name"), kb::Term::literal("joANN"));
  tx.commit();
  reasoner::Reasoner r(store, parseRuleText(R"(@prefix ex: <http://ex.org/>.
[(?x ex:name ?n) regex(?n, '(?i)ann') -> (?x ex:is ex:ann)]
[(?x ex:name ?n) regex(?n, '(?i).*(a)nn.*', ?g) -> (?x ex:group ?g)]
)",
                                            "jena.rules"));
  r.materialize();
  std::vector<std::string> got;
  auto c = store.match({kb::kAny, store.lookup(ex("is")), kb::kAny});
  kb::Triple t;
  while (c.next(t)) got.push_back(store.dictionary().value(t.s));
  EXPECT_EQ(got, std::vector<std::string>{"http://ex.org/a"});
  std::vector<std::string> groups;
  auto g = store.match({kb::kAny, store.lookup(ex("group")), kb::kAny});
  while (g.next(t))
    groups.push_back(store.dictionary().value(t.s) + " " + store.dictionary().value(t.o));
  std::sort(groups.begin(), groups.end());
  EXPECT_EQ(groups, (std::vector<std::string>{"http://ex.org/a A", "http://ex.org/b A",
                                              "http://ex.org/c A"}));
}

}  // namespace
}  // namespace ontoplan::rules
