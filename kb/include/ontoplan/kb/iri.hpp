#pragma once
// IRI references: resolution against a base (RFC 3986, section 5).
#include <string>
#include <string_view>

namespace ontoplan::kb {

/// Whether `ref` starts with a scheme ("http:", "urn:", "file:"): an absolute IRI.
bool hasScheme(std::string_view ref);

/// `ref` resolved against the absolute IRI `base` by RFC 3986's algorithm (section 5.2.2):
/// "../a" against "http://ex.org/b/c/d" is "http://ex.org/b/a". An absolute `ref` is returned
/// as it is.
std::string resolveIri(std::string_view base, std::string_view ref);

}  // namespace ontoplan::kb
