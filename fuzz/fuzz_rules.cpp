// libFuzzer target: the rule parser and checker, then a bounded materialisation of whatever
// parses (on a tiny store), so that the compiled joins see odd rules too.
#include <cstdint>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ontoplan;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto rules = rules::parseRuleText(text, "fuzz.rules");
    kb::Store store;
    auto tx = store.begin();
    tx.add(kb::Term::iri("http://ex.org/a"), kb::Term::iri("http://ex.org/p"),
           kb::Term::integer(2));
    tx.add(kb::Term::iri("http://ex.org/a"),
           kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"),
           kb::Term::iri("http://ex.org/C"));
    tx.commit();
    reasoner::Reasoner r(store, std::move(rules), reasoner::BuiltinRegistry::standard(),
                         {.maxDerived = 2000});
    r.materialize();
  } catch (const base::InputError&) {
  } catch (const reasoner::DerivationLimitExceeded&) {
  }
  return 0;
}
