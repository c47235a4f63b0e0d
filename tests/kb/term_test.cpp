#include <gtest/gtest.h>

#include <cmath>

#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/term.hpp"
#include "ontoplan/kb/vocabulary.hpp"

using namespace ontoplan::kb;

TEST(Term, LiteralsAlwaysHaveADatatype) {
  EXPECT_EQ(Term::literal("x").datatype, vocab::kXsdString);
  auto t = Term::langLiteral("hallo", "DE");
  EXPECT_EQ(t.datatype, vocab::kRdfLangString);
  EXPECT_EQ(t.lang, "de");
}

TEST(Term, NTriplesForms) {
  EXPECT_EQ(Term::iri("http://a/b").toNTriples(), "<http://a/b>");
  EXPECT_EQ(Term::blank("b1").toNTriples(), "_:b1");
  EXPECT_EQ(Term::literal("a\"b\\c\nd").toNTriples(), "\"a\\\"b\\\\c\\nd\"");
  EXPECT_EQ(Term::langLiteral("chat", "fr").toNTriples(), "\"chat\"@fr");
  EXPECT_EQ(Term::integer(42).toNTriples(), "\"42\"^^<http://www.w3.org/2001/XMLSchema#integer>");
}

TEST(Term, NumbersParseByDatatype) {
  EXPECT_EQ(Term::integer(-7).number()->integer, -7);
  EXPECT_EQ(Term::literal("+12", std::string(vocab::kXsdInteger)).number()->integer, 12);
  EXPECT_DOUBLE_EQ(Term::literal("2.50", std::string(vocab::kXsdDecimal)).number()->real, 2.5);
  EXPECT_DOUBLE_EQ(Term::literal("1.5E2", std::string(vocab::kXsdDouble)).number()->real, 150.0);
  EXPECT_TRUE(std::isinf(Term::literal("-INF", std::string(vocab::kXsdDouble)).number()->real));
  EXPECT_FALSE(Term::literal("12").number());  // xsd:string is not numeric
  EXPECT_FALSE(Term::literal("1.5", std::string(vocab::kXsdInteger)).number());
  EXPECT_FALSE(Term::literal("abc", std::string(vocab::kXsdDouble)).number());
  EXPECT_FALSE(Term::literal("1e5", std::string(vocab::kXsdDecimal)).number());
  EXPECT_FALSE(Term::iri("http://x/1").number());
}

TEST(Term, NumbersCompareAcrossDatatypes) {
  auto two = *Term::integer(2).number();
  auto twoDec = *Term::literal("2.0", std::string(vocab::kXsdDecimal)).number();
  auto big = *Term::integer(9007199254740993).number();  // not exact as a double
  auto bigMinus = *Term::integer(9007199254740992).number();
  EXPECT_TRUE(compare(two, twoDec) == 0);
  EXPECT_TRUE(compare(big, bigMinus) > 0);  // exact integer comparison
  EXPECT_TRUE(compare(Number::ofDouble(1.5), two) < 0);
}

TEST(Term, FormatNumberRoundTrips) {
  EXPECT_EQ(formatNumber(Number::ofInteger(-3)), "-3");
  EXPECT_EQ(formatNumber(Number::ofDecimal(2.5)), "2.5");
  EXPECT_EQ(formatNumber(Number::ofDecimal(3)), "3.0");
  EXPECT_EQ(formatNumber(Number::ofDouble(150)), "1.5E2");
  for (double v : {0.1, 1e-9, 12345.678, -2.0}) {
    auto back = parseNumber(formatNumber(Number::ofDouble(v)), vocab::kXsdDouble);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->real, v);
  }
}

TEST(PrefixMap, ExpandAndShorten) {
  auto m = PrefixMap::withStandardPrefixes();
  m.set("ex", "http://example.org/");
  m.set("exs", "http://example.org/sub/");
  EXPECT_EQ(*m.expand("rdf:type"), vocab::kRdfType);
  EXPECT_EQ(*m.expand("ex:a"), "http://example.org/a");
  EXPECT_FALSE(m.expand("nope:a"));
  EXPECT_FALSE(m.expand("plain"));
  EXPECT_EQ(*m.shorten("http://example.org/sub/x"), "exs:x");  // longest namespace wins
  EXPECT_EQ(*m.shorten("http://example.org/a"), "ex:a");
  EXPECT_FALSE(m.shorten("http://example.org/has space"));
  EXPECT_FALSE(m.shorten("http://other.org/a"));
}
