#pragma once
// SPARQL's MD5, SHA1, SHA256, SHA384 and SHA512 (internal to sparql/): the lower-case hex
// digest of a string's UTF-8 bytes, through OpenSSL's libcrypto.
#include <optional>
#include <string>
#include <string_view>

namespace ontoplan::sparql::detail {

/// `function` is the upper-case SPARQL name; empty for another name.
std::optional<std::string> hexDigest(std::string_view function, std::string_view text);

}  // namespace ontoplan::sparql::detail
