// The one reader of string escapes and bare numbers that N-Triples, Turtle, SPARQL, the rule
// files and the query patterns share: every escape, the UTF-8 bytes written by hand (not by
// the code under test), and each malformed escape reported at its backslash.
#include <gtest/gtest.h>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/literal_text.hpp"
#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/vocabulary.hpp"

using namespace ontoplan::kb;
using namespace ontoplan::base;

namespace {

std::string unescaped(std::string_view body) {
  std::string out;
  auto bad = appendUnescaped(body, out);
  EXPECT_FALSE(bad) << body << ": " << (bad ? bad->message : "");
  return out;
}

EscapeError escapeError(std::string_view body) {
  std::string out;
  auto bad = appendUnescaped(body, out);
  EXPECT_TRUE(bad) << body;
  return bad.value_or(EscapeError{});
}

}  // namespace

TEST(LiteralText, EveryEscapeReads) {
  EXPECT_EQ(unescaped(R"(a\tb\bc\nd\re\ff\"g\'h\\i)"), "a\tb\bc\nd\re\ff\"g'h\\i");
  EXPECT_EQ(unescaped(R"(caf\u00e9)"), "caf\xc3\xa9");
  EXPECT_EQ(unescaped(R"(\U0001F600)"), "\xf0\x9f\x98\x80");
  EXPECT_EQ(unescaped(R"(\uD83D\uDE00)"), "\xf0\x9f\x98\x80");  // a UTF-16 pair: one character
  EXPECT_EQ(unescaped(R"(\u20AC\u20ac)"), "\xe2\x82\xac\xe2\x82\xac");  // either case of hex
  EXPECT_EQ(unescaped("no escapes at all"), "no escapes at all");
  EXPECT_EQ(unescaped(""), "");
}

TEST(LiteralText, BadEscapesAreErrorsAtTheirBackslash) {
  auto e = escapeError(R"(ab\qc)");
  EXPECT_EQ(e.offset, 2u);
  EXPECT_EQ(e.message.rfind("unknown escape \\q", 0), 0u) << e.message;
  e = escapeError(R"(x\uD800y)");
  EXPECT_EQ(e.offset, 1u);
  EXPECT_EQ(e.message, "\\uD800 is a lone surrogate, not a character");
  e = escapeError(R"(\uDE00\uD83D)");  // a low surrogate first is no pair
  EXPECT_EQ(e.offset, 0u);
  e = escapeError(R"(ok \U00110000)");
  EXPECT_EQ(e.offset, 3u);
  EXPECT_EQ(e.message, "\\U00110000 is past U+10FFFF, not a character");
  EXPECT_EQ(escapeError(R"(\u12)").message, "truncated escape \\u12");
  EXPECT_EQ(escapeError(R"(\u12G4)").message, "bad hex digit in escape \\u12G4");
  EXPECT_EQ(escapeError("ends with \\").offset, 10u);
}

TEST(LiteralText, ClosingQuoteSkipsEscapedQuotes) {
  EXPECT_EQ(closingQuote(R"('it\'s' rest)", 0), 6u);
  EXPECT_EQ(closingQuote(R"("a\\" b")", 0), 4u);  // an escaped backslash, then the quote
  EXPECT_EQ(closingQuote(R"("never closed)", 0), std::string_view::npos);
}

TEST(LiteralText, BareNumbersTakeTurtlesDatatypes) {
  EXPECT_EQ(bareNumberDatatype("42"), vocab::kXsdInteger);
  EXPECT_EQ(bareNumberDatatype("-4.5"), vocab::kXsdDecimal);
  EXPECT_EQ(bareNumberDatatype("1e3"), vocab::kXsdDouble);
  EXPECT_EQ(bareNumberDatatype("1.5E-2"), vocab::kXsdDouble);
}

// The query patterns (REPL, `ontoplan query --pattern`) read strings with the same escapes:
// before, '\u00e9' became "u00e9" there.
TEST(LiteralText, PatternStringsReadEveryEscape) {
  PrefixMap prefixes;
  prefixes.set("ex", "http://ex.org/");
  auto ts = parseTriples(R"((ex:a ex:name "caf\u00e9\tbar") (ex:a ex:q 'it\'s'))", prefixes);
  ASSERT_EQ(ts.size(), 2u);
  EXPECT_EQ(ts[0][2], Term::literal("caf\xc3\xa9\tbar"));
  EXPECT_EQ(ts[1][2], Term::literal("it's"));
  try {
    parseTriples(R"((ex:a ex:name "bad \x escape"))", prefixes, "t");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].format().rfind("t:1:20: unknown escape \\x", 0), 0u)
        << e.diagnostics()[0].format();
  }
}
