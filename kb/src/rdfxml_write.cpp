// RDF/XML out through raptor2's serializer (rdfxml-abbrev: one element per subject, the
// store's prefixes as XML namespaces), fed the triples in export order so the file is the same
// for the same graph.
#include <raptor2.h>

#include <ostream>

#include "ontoplan/kb/rdf_io.hpp"

namespace ontoplan::kb {

namespace {

raptor_term* termOf(raptor_world* world, const Dictionary& d, TermId id) {
  Term t = d.term(id);
  auto u = [](const std::string& s) { return reinterpret_cast<const unsigned char*>(s.c_str()); };
  switch (t.kind) {
    case TermKind::Iri:
      return raptor_new_term_from_uri_string(world, u(t.value));
    case TermKind::Blank:
      return raptor_new_term_from_blank(world, u(t.value));
    case TermKind::Literal: {
      raptor_uri* dt = nullptr;
      if (t.lang.empty() && t.datatype != "http://www.w3.org/2001/XMLSchema#string")
        dt = raptor_new_uri(world, u(t.datatype));
      raptor_term* r = raptor_new_term_from_counted_literal(
          world, u(t.value), t.value.size(), dt, t.lang.empty() ? nullptr : u(t.lang),
          static_cast<unsigned char>(t.lang.size()));
      if (dt) raptor_free_uri(dt);
      return r;
    }
  }
  return nullptr;
}

}  // namespace

void writeRdfXml(const Store& store, std::ostream& out) {
  raptor_world* world = raptor_new_world();
  raptor_serializer* ser = raptor_new_serializer(world, "rdfxml-abbrev");
  void* buffer = nullptr;
  std::size_t length = 0;
  raptor_iostream* io = raptor_new_iostream_to_string(world, &buffer, &length, malloc);
  raptor_serializer_start_to_iostream(ser, nullptr, io);
  for (const auto& [prefix, iri] : store.prefixes().entries()) {
    raptor_uri* ns = raptor_new_uri(world, reinterpret_cast<const unsigned char*>(iri.c_str()));
    raptor_serializer_set_namespace(
        ser, ns, prefix.empty() ? nullptr : reinterpret_cast<const unsigned char*>(prefix.c_str()));
    raptor_free_uri(ns);
  }
  const Dictionary& d = store.dictionary();
  for (const auto& t : sortedForExport(store)) {
    raptor_statement* st = raptor_new_statement_from_nodes(
        world, termOf(world, d, t.s), termOf(world, d, t.p), termOf(world, d, t.o), nullptr);
    raptor_serializer_serialize_statement(ser, st);
    raptor_free_statement(st);
  }
  raptor_serializer_serialize_end(ser);
  raptor_free_serializer(ser);
  raptor_free_iostream(io);  // writes the string
  if (buffer) {
    out.write(static_cast<const char*>(buffer), static_cast<std::streamsize>(length));
    free(buffer);
  }
  raptor_free_world(world);
}

}  // namespace ontoplan::kb
