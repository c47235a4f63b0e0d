// libcrypto (OpenSSL 3, Debian's libssl-dev, which Debian's cpp-httplib already depends on):
// the kept implementation of these digests, rather than five written here.
#include "hash_functions.hpp"

#include <openssl/evp.h>

#include <cstdio>

namespace ontoplan::sparql::detail {

std::optional<std::string> hexDigest(std::string_view function, std::string_view text) {
  const EVP_MD* md = function == "MD5"      ? EVP_md5()
                     : function == "SHA1"   ? EVP_sha1()
                     : function == "SHA256" ? EVP_sha256()
                     : function == "SHA384" ? EVP_sha384()
                     : function == "SHA512" ? EVP_sha512()
                                            : nullptr;
  if (!md) return std::nullopt;
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(text.data(), text.size(), digest, &length, md, nullptr) != 1) return std::nullopt;
  std::string out;
  char hex[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(hex, sizeof hex, "%02x", digest[i]);
    out += hex;
  }
  return out;
}

}  // namespace ontoplan::sparql::detail
