// RDF/XML in and out (raptor2), N-Quads and TriG default graphs (serd): what each file holds,
// written by hand as N-Triples; errors with their position; every load all or nothing.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"

using namespace ontoplan::kb;
using namespace ontoplan::base;

namespace {

const std::string kDir = std::string(ONTOPLAN_TEST_DATA) + "/rdfxml/";

std::set<std::string> lines(const Store& store) {
  std::ostringstream out;
  writeNTriples(store, out);
  std::set<std::string> s;
  std::istringstream in(out.str());
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) s.insert(l);
  return s;
}

std::set<std::string> fileLines(const std::string& path) {
  std::set<std::string> s;
  std::istringstream in(readFile(path));
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) s.insert(l);
  return s;
}

std::string firstError(Store& store, const std::string& text, RdfSyntax syntax) {
  RdfLoader loader(store);
  loader.addText(text, syntax, "in", "http://base.org/");
  try {
    loader.commit();
  } catch (const InputError& e) {
    return e.diagnostics().front().format();
  }
  return "no error";
}

}  // namespace

TEST(RdfXml, AnOntologyAsProtegeSavesItLoads) {
  Store store;
  loadFile(store, kDir + "protege_style.owl");
  EXPECT_EQ(lines(store), fileLines(kDir + "protege_style.nt"));
  // xmlns declarations become prefixes (the default namespace too).
  EXPECT_EQ(store.prefixes().expand(":Pillar").value_or(""), "http://ontoplan.org/auv-onto#Pillar");
}

TEST(RdfXml, TheExportReloadsAsTheSameGraph) {
  Store store;
  loadFile(store, kDir + "protege_style.owl");
  std::ostringstream xml;
  writeRdfXml(store, xml);
  Store again;
  RdfLoader loader(again);
  loader.addText(xml.str(), RdfSyntax::RdfXml, "export.rdf", "http://base.org/");
  loader.commit();
  EXPECT_EQ(lines(again), lines(store));
}

TEST(RdfXml, ABadFileIsRefusedWithItsLineAndLoadsNothing) {
  Store store;
  loadFile(store, kDir + "protege_style.owl");
  auto before = lines(store);
  std::string bad =
      "<?xml version=\"1.0\"?>\n<rdf:RDF "
      "xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">\n"
      "  <rdf:Description rdf:about=\"http://x/a\">\n    <bad\n</rdf:RDF>\n";
  EXPECT_EQ(firstError(store, bad, RdfSyntax::RdfXml).rfind("in:4", 0), 0u);
  EXPECT_EQ(lines(store), before);
}

TEST(RdfXml, NQuadsAndTrigLoadTheirDefaultGraphAndRefuseNamedOnes) {
  Store store;
  RdfLoader loader(store);
  loader.addText("@prefix ex: <http://ex.org/> .\nex:a ex:p ex:b .\n{ ex:c ex:p ex:d }\n",
                 RdfSyntax::TriG, "t.trig");
  loader.addText("<http://ex.org/e> <http://ex.org/p> \"x\" .\n", RdfSyntax::NQuads, "t.nq");
  loader.commit();
  EXPECT_EQ(lines(store).size(), 3u);
  EXPECT_EQ(firstError(store, "<http://ex.org/a> <http://ex.org/p> \"y\" <http://ex.org/g> .\n",
                       RdfSyntax::NQuads),
            "in:1:41: a statement in the named graph <http://ex.org/g>: ontoplan loads the "
            "default graph only");
  EXPECT_EQ(lines(store).size(), 3u);
}
