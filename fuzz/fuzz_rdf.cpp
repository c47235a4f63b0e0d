// libFuzzer target: N-Triples and Turtle import (all or nothing), then export.
#include <cstdint>
#include <sstream>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ontoplan;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  for (auto syntax : {kb::RdfSyntax::NTriples, kb::RdfSyntax::Turtle}) {
    kb::Store store;
    try {
      kb::RdfLoader loader(store);
      loader.addText(text, syntax, "fuzz");
      loader.commit();
      std::ostringstream out;
      kb::writeNTriples(store, out);
      kb::writeTurtle(store, out);
    } catch (const base::InputError&) {
      if (store.size() != 0) __builtin_trap();  // a failed load must leave nothing behind
    }
  }
  return 0;
}
