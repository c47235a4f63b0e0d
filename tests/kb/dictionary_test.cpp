#include <gtest/gtest.h>

#include <random>

#include "ontoplan/kb/dictionary.hpp"
#include "ontoplan/kb/vocabulary.hpp"

using namespace ontoplan::kb;

TEST(Dictionary, InternsDenseIdsAndRoundTrips) {
  Dictionary d;
  std::vector<Term> terms = {Term::iri("http://ex.org/a"),
                             Term::iri("http://ex.org/b#c"),
                             Term::iri("urn:x"),
                             Term::iri("noscheme"),
                             Term::blank("b0"),
                             Term::literal("a"),
                             Term::literal("a", "http://ex.org/dt"),
                             Term::langLiteral("a", "en"),
                             Term::langLiteral("a", "en-GB"),
                             Term::integer(5),
                             Term::literal(""),
                             Term::iri("http://ex.org/")};
  for (std::size_t i = 0; i < terms.size(); ++i) EXPECT_EQ(d.intern(terms[i]), i) << i;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    EXPECT_EQ(d.intern(terms[i]), i) << "re-intern " << i;
    EXPECT_EQ(d.term(static_cast<TermId>(i)), terms[i]) << i;
    EXPECT_EQ(*d.find(terms[i]), i);
  }
  EXPECT_EQ(d.size(), terms.size());
  EXPECT_FALSE(d.find(Term::iri("http://ex.org/zzz")));
  EXPECT_FALSE(d.find(Term::iri("http://unknown-namespace.org/a")));
  EXPECT_FALSE(d.find(Term::literal("a", "http://unknown/dt")));
  // The same text as IRI, blank and literal are three terms.
  EXPECT_NE(d.intern(Term::iri("b0")), d.intern(Term::blank("b0")));
}

TEST(Dictionary, ManyTermsSurviveRehashAndTruncate) {
  Dictionary d;
  std::vector<std::string> names;
  for (int i = 0; i < 50000; ++i)
    names.push_back("http://ex.org/ns" + std::to_string(i % 7) + "/t" + std::to_string(i));
  for (std::size_t i = 0; i < names.size(); ++i) ASSERT_EQ(d.internIri(names[i]), i);
  d.truncate(20000);
  EXPECT_EQ(d.size(), 20000u);
  std::mt19937 rng(1);
  for (int k = 0; k < 5000; ++k) {
    std::size_t i = rng() % names.size();
    auto got = d.findIri(names[i]);
    if (i < 20000) {
      ASSERT_TRUE(got) << i;
      EXPECT_EQ(*got, i);
      EXPECT_EQ(d.value(*got), names[i]);
    } else {
      EXPECT_FALSE(got) << i;
    }
  }
  // Re-interning after truncation gives the next dense ids.
  EXPECT_EQ(d.internIri(names[30000]), 20000u);
  EXPECT_EQ(d.internIri(names[5]), 5u);
}

TEST(Dictionary, NumbersFromLiterals) {
  Dictionary d;
  auto i = d.internLiteral("42", vocab::kXsdInteger);
  auto s = d.internLiteral("42", {});
  EXPECT_EQ(d.number(i)->integer, 42);
  EXPECT_FALSE(d.number(s));
  EXPECT_EQ(d.datatype(s), vocab::kXsdString);
  auto l = d.internLiteral("hi", {}, "EN");
  EXPECT_EQ(d.lang(l), "en");
  EXPECT_EQ(d.datatype(l), vocab::kRdfLangString);
}
