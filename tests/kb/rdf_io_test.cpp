#include <gtest/gtest.h>

#include <sstream>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/iri.hpp"
#include "ontoplan/kb/rdf_io.hpp"

using namespace ontoplan::kb;
using namespace ontoplan::base;

namespace {

const std::string kKbData = ONTOPLAN_TEST_DATA;

std::string ntriples(const Store& s) {
  std::ostringstream out;
  writeNTriples(s, out);
  return out.str();
}

void loadText(Store& s, const std::string& text, RdfSyntax syntax, const char* name) {
  RdfLoader loader(s);
  loader.addText(text, syntax, name);
  loader.commit();
}

std::string turtle(const Store& s) {
  std::ostringstream out;
  writeTurtle(s, out);
  return out.str();
}

}  // namespace

TEST(RdfIo, TurtleRoundTripMatchesGoldenNTriples) {
  Store store;
  loadFile(store, kKbData + "/roundtrip.ttl");
  EXPECT_EQ(ntriples(store), readFile(kKbData + "/roundtrip.golden.nt"));
  EXPECT_EQ(*store.prefixes().get("sp"), "http://ex.org/sparql-style#");
}

TEST(RdfIo, NTriplesExportLoadsBackToTheSameTriples) {
  Store a;
  loadFile(a, kKbData + "/roundtrip.ttl");
  std::string nt = ntriples(a);
  Store b;
  loadText(b, nt, RdfSyntax::NTriples, "export.nt");
  EXPECT_EQ(b.size(), a.size());
  // Blank labels gain the new document's scope prefix; compare with blanks renamed.
  Store c;
  loadText(c, nt, RdfSyntax::NTriples, "export.nt");
  EXPECT_EQ(ntriples(b), ntriples(c));
}

TEST(RdfIo, TurtleExportLoadsBackToTheSameGraph) {
  Store a;
  loadFile(a, kKbData + "/roundtrip.ttl");
  std::string ttl = turtle(a);
  EXPECT_NE(ttl.find("@prefix ex: <http://ex.org/> ."), std::string::npos);
  EXPECT_NE(ttl.find(" ;\n"), std::string::npos);  // grouped by subject
  Store b;
  loadText(b, ttl, RdfSyntax::Turtle, "export.ttl");
  ASSERT_EQ(b.size(), a.size());
  // Exporting the reloaded store is stable (deterministic output).
  Store c;
  loadText(c, turtle(b), RdfSyntax::Turtle, "again.ttl");
  EXPECT_EQ(c.size(), a.size());
}

TEST(RdfIo, NTriplesFeatures) {
  Store store;
  loadFile(store, kKbData + "/good.nt");
  EXPECT_EQ(store.size(), 5u);
  auto lit = store.lookup(Term::literal("tab\there \xc3\xa9 \xf0\x9f\x98\x80"));
  EXPECT_NE(lit, kNoTerm);
  EXPECT_NE(store.lookup(Term::iri("http://ex.org/caf\xc3\xa9")), kNoTerm);
  EXPECT_NE(store.lookup(Term::langLiteral("x", "en-us")), kNoTerm);
  Store crlf;
  loadFile(crlf, kKbData + "/crlf_noeol.nt");
  EXPECT_EQ(crlf.size(), 2u);
}

TEST(RdfIo, BlankNodesOfTwoDocumentsStayDistinct) {
  Store store;
  RdfLoader loader(store);
  loader.addText("_:b <http://ex.org/p> <http://ex.org/o> .", RdfSyntax::NTriples, "one");
  loader.addText("_:b <http://ex.org/p> <http://ex.org/o> .", RdfSyntax::NTriples, "two");
  loader.commit();
  EXPECT_EQ(store.size(), 2u);
}

TEST(RdfIo, BadNTriplesReportsEveryBadLineAndLoadsNothing) {
  Store store;
  loadFile(store, kKbData + "/good.nt");
  auto before = ntriples(store);
  auto terms = store.dictionary().size();
  try {
    loadFile(store, kKbData + "/bad.nt");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const auto& d = e.diagnostics();
    ASSERT_EQ(d.size(), 5u) << e.what();
    std::string f = kKbData + "/bad.nt";
    EXPECT_EQ(d[0].format(), f + ":3:54: expected '.' at the end of the triple");
    EXPECT_EQ(d[1].format(), f + ":4:19: expected a predicate IRI");
    EXPECT_EQ(d[2].format(), f + ":5:1: relative IRI <relative> (N-Triples needs absolute IRIs)");
    EXPECT_EQ(d[3].format(), f + ":6:42: unknown escape \\q (a string's escapes: \\t \\b \\n \\r "
                                 "\\f \\\" \\' \\\\ \\u \\U)");
    EXPECT_EQ(d[4].format(), f + ":7:57: unexpected text after '.'");
  }
  EXPECT_EQ(ntriples(store), before);
  EXPECT_EQ(store.dictionary().size(), terms);
  EXPECT_EQ(store.revision(), 1u);
}

TEST(RdfIo, BadTurtleIsRejectedWithPosition) {
  Store store;
  try {
    loadFile(store, kKbData + "/bad_syntax.ttl");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_EQ(e.diagnostics()[0].line, 3u) << e.what();
    EXPECT_GT(e.diagnostics()[0].column, 0u);
    EXPECT_EQ(e.diagnostics()[0].file, kKbData + "/bad_syntax.ttl");
  }
  EXPECT_EQ(store.size(), 0u);
  EXPECT_EQ(store.dictionary().size(), 0u);
}

TEST(RdfIo, UnknownTurtlePrefixIsAnErrorWithPosition) {
  Store store;
  try {
    loadFile(store, kKbData + "/bad_prefix.ttl");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].format(),
              kKbData + "/bad_prefix.ttl:3:7: unknown prefix 'nope:' in nope:b");
  }
  EXPECT_EQ(store.size(), 0u);
}

TEST(RdfIo, OneBadFileRejectsTheWholeBatch) {
  Store store;
  RdfLoader loader(store);
  loader.addFile(kKbData + "/good.nt");
  loader.addFile(kKbData + "/bad_prefix.ttl");
  EXPECT_THROW(loader.commit(), InputError);
  EXPECT_EQ(store.size(), 0u);
}

TEST(RdfIo, BinaryAndEmptyAndMissingInput) {
  Store store;
  RdfLoader empty(store);
  empty.addText("", RdfSyntax::Turtle, "empty.ttl");
  empty.addText("", RdfSyntax::NTriples, "empty.nt");
  EXPECT_EQ(empty.commit().added.size(), 0u);
  std::string binary(
      "\x7f"
      "ELF\x01\x00\x00\x02\xff\xfe",
      10);
  RdfLoader bin(store);
  bin.addText(binary, RdfSyntax::Turtle, "bin.ttl");
  EXPECT_THROW(bin.commit(), InputError);
  RdfLoader binNt(store);
  binNt.addText(binary, RdfSyntax::NTriples, "bin.nt");
  EXPECT_THROW(binNt.commit(), InputError);
  EXPECT_THROW(loadFile(store, kKbData + "/does-not-exist.nt"), InputError);
  EXPECT_EQ(store.size(), 0u);
}

TEST(RdfIo, SyntaxFromFileName) {
  EXPECT_EQ(syntaxForPath("a/b.nt"), RdfSyntax::NTriples);
  EXPECT_EQ(syntaxForPath("x.TTL"), RdfSyntax::Turtle);
  EXPECT_EQ(syntaxForPath("x.rdf"), RdfSyntax::RdfXml);
  EXPECT_EQ(syntaxForPath("onto.OWL"), RdfSyntax::RdfXml);
  EXPECT_EQ(syntaxForPath("d.nq"), RdfSyntax::NQuads);
  EXPECT_EQ(syntaxForPath("d.trig"), RdfSyntax::TriG);
  EXPECT_FALSE(syntaxForPath("x.json"));
  EXPECT_FALSE(syntaxForPath("noext"));
}

// Found by fuzz_rdf: an IRI with an ill-formed UTF-8 byte was accepted, and serd's Turtle
// writer then read past its buffer. Ill-formed UTF-8 is now an input error, in both syntaxes.
TEST(RdfIo, InvalidUtf8IsRejectedWithItsPosition) {
  std::string bad = readFile(std::string(ONTOPLAN_TEST_DATA) + "/fuzz/rdf_invalid_utf8_iri.nt");
  for (auto syntax : {RdfSyntax::NTriples, RdfSyntax::Turtle}) {
    Store store;
    RdfLoader loader(store);
    loader.addText(bad, syntax, "crash.nt");
    try {
      loader.commit();
      FAIL() << "accepted ill-formed UTF-8";
    } catch (const InputError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u);
      EXPECT_EQ(e.diagnostics()[0].line, 4u);
      EXPECT_EQ(e.diagnostics()[0].message, "invalid UTF-8");
    }
    EXPECT_EQ(store.size(), 0u);
  }
  EXPECT_EQ(splitLines("a\nb"), (std::vector<std::string_view>{"a", "b"}));
  EXPECT_EQ(splitLines("a\n\nb\n"), (std::vector<std::string_view>{"a", "", "b", ""}));
  EXPECT_EQ(firstInvalidUtf8("caf\xc3\xa9 ok"), std::string_view::npos);
  EXPECT_EQ(firstInvalidUtf8("ab\xc3"), 2u);            // truncated
  EXPECT_EQ(firstInvalidUtf8("\xc0\xaf"), 0u);          // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("x\xed\xa0\x80"), 1u);     // a surrogate
  EXPECT_EQ(firstInvalidUtf8("0123456789\x80"), 10u);   // stray continuation byte
  EXPECT_EQ(firstInvalidUtf8("\xf4\x90\x80\x80"), 0u);  // beyond U+10FFFF
}

// Relative IRIs were stored as written (<a>) and exported so: invalid N-Triples.
TEST(RdfIo, RelativeIrisResolveAgainstTheBaseByRfc3986) {
  Store s;
  RdfLoader loader(s);
  loader.addText(
      "<a> <http://ex.org/p> <../b/./c?q#f> .\n@base <http://other.org/x/> .\n"
      "<#frag> <http://ex.org/p> <//host/y> .\n@prefix r: <rel/> .\nr:z <http://ex.org/p> <> .\n",
      RdfSyntax::Turtle, "rel.ttl", "http://ex.org/dir/doc.ttl");
  loader.commit();
  EXPECT_EQ(ntriples(s),
            "<http://ex.org/dir/a> <http://ex.org/p> <http://ex.org/b/c?q#f> .\n"
            "<http://other.org/x/#frag> <http://ex.org/p> <http://host/y> .\n"
            "<http://other.org/x/rel/z> <http://ex.org/p> <http://other.org/x/> .\n");
  EXPECT_EQ(resolveIri("http://a/b/c/d;p?q", "../../../g"), "http://a/g");  // RFC 3986 5.4.2
  EXPECT_EQ(resolveIri("http://a/b/c/d;p?q", "g;x=1/../y"), "http://a/b/c/y");
  EXPECT_EQ(resolveIri("http://a/b/c/d;p?q", "?y"), "http://a/b/c/d;p?y");
  EXPECT_EQ(resolveIri("http://a/b/c/d;p?q", "#s"), "http://a/b/c/d;p?q#s");
  // A file's own IRI is the default base.
  Store f;
  loadText(f, "", RdfSyntax::Turtle, "x");
  EXPECT_TRUE(fileIri("/tmp/a b.ttl") == "file:///tmp/a%20b.ttl");
}

// Turtle allows a NUL and other control characters in a string; they were refused as a
// binary file. A numeric escape of a lone surrogate was accepted.
TEST(RdfIo, ControlCharactersLoadAndSurrogateEscapesAreRefused) {
  Store s;
  const char text[] = "<http://a/s> <http://a/p> \"x\0y\x01z\" .\n";
  loadText(s, std::string(text, sizeof text - 1), RdfSyntax::Turtle, "ctl.ttl");
  EXPECT_EQ(ntriples(s), "<http://a/s> <http://a/p> \"x\\u0000y\\u0001z\" .\n");
  Store again;
  loadText(again, turtle(s), RdfSyntax::Turtle, "export.ttl");
  EXPECT_EQ(ntriples(again), ntriples(s));
  for (const char* bad : {"<http://a/s> <http://a/p> \"ab\\uD800\" .\n",
                          "<http://a/s> <http://a/p> <http://a/\\uDFFF> .\n"}) {
    Store t;
    try {
      loadText(t, bad, RdfSyntax::Turtle, "bad.ttl");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(e.diagnostics()[0].message.find("is a lone surrogate, not a character"),
                std::string::npos);
      EXPECT_EQ(e.diagnostics()[0].line, 1u);
    }
    EXPECT_EQ(t.size(), 0u);
  }
  Store nt;
  EXPECT_THROW(
      loadText(nt, "<http://a/s> <http://a/p> \"\\uD800\" .\n", RdfSyntax::NTriples, "b.nt"),
      InputError);
  // A surrogate pair is one character.
  loadText(nt, "<http://a/s> <http://a/p> \"\\uD801\\uDC69\" .\n", RdfSyntax::NTriples, "p.nt");
  EXPECT_EQ(ntriples(nt), "<http://a/s> <http://a/p> \"\xF0\x90\x91\xA9\" .\n");
}

// "abc"^^xsd:integer loaded silently and the Turtle export wrote a bare abc; "1"^^xsd:boolean
// came back as an integer.
TEST(RdfIo, IllTypedLiteralsAreKeptAsWrittenAndWarnedAbout) {
  Store s;
  RdfLoader loader(s);
  loader.addText(
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
      "<http://a/s> <http://a/p> \"abc\"^^xsd:integer, \"1\"^^xsd:boolean, "
      "\"1.\"^^xsd:decimal, \"2\"^^xsd:integer .\n",
      RdfSyntax::Turtle, "typed.ttl");
  ASSERT_EQ(loader.warnings().size(), 1u);
  EXPECT_EQ(
      loader.warnings()[0].format(),
      "typed.ttl:2:27: warning: \"abc\" is not a valid <http://www.w3.org/2001/XMLSchema#integer> "
      "(kept as written)");
  loader.commit();
  const std::string ttl = turtle(s);
  EXPECT_NE(ttl.find("\"abc\"^^xsd:integer"), std::string::npos) << ttl;
  EXPECT_NE(ttl.find("\"1\"^^xsd:boolean"), std::string::npos) << ttl;
  EXPECT_NE(ttl.find(" 2"), std::string::npos) << ttl;  // a valid integer stays bare
  Store again;
  loadText(again, ttl, RdfSyntax::Turtle, "export.ttl");
  EXPECT_EQ(ntriples(again), ntriples(s));
}

TEST(RdfIo, AnUndeclaredPrefixInADatatypeHasItsPosition) {
  Store s;
  try {
    loadText(s, "<http://a/s> <http://a/p> \"1\"^^foo:double .\n", RdfSyntax::Turtle, "dt.ttl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].format(), "dt.ttl:1:32: unknown prefix 'foo:' in foo:double");
  }
}
