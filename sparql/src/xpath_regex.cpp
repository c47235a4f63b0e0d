#define PCRE2_CODE_UNIT_WIDTH 8
#include "xpath_regex.hpp"

#include <pcre2.h>

namespace ontoplan::sparql::detail {

struct XPathRegex::Impl {
  pcre2_code* code = nullptr;
  bool literal = false;
  ~Impl() {
    if (code) pcre2_code_free(code);
  }
};

std::optional<XPathRegex> XPathRegex::compile(std::string_view pattern, std::string_view flags) {
  std::uint32_t options = PCRE2_UTF | PCRE2_MATCH_INVALID_UTF;
  for (char f : flags) {
    switch (f) {
      case 'i':
        options |= PCRE2_CASELESS;
        break;
      case 's':
        options |= PCRE2_DOTALL;
        break;
      case 'm':
        options |= PCRE2_MULTILINE;
        break;
      case 'x':
        options |= PCRE2_EXTENDED;
        break;
      case 'q':
        options |= PCRE2_LITERAL;
        break;
      default:
        return std::nullopt;
    }
  }
  int error = 0;
  PCRE2_SIZE at = 0;
  pcre2_code* code = pcre2_compile(reinterpret_cast<PCRE2_SPTR>(pattern.data()), pattern.size(),
                                   options, &error, &at, nullptr);
  if (!code) return std::nullopt;
  XPathRegex r;
  r.impl_ = std::make_unique<Impl>();
  r.impl_->code = code;
  r.impl_->literal = (options & PCRE2_LITERAL) != 0;
  return r;
}

XPathRegex::~XPathRegex() = default;
XPathRegex::XPathRegex(XPathRegex&&) noexcept = default;
XPathRegex& XPathRegex::operator=(XPathRegex&&) noexcept = default;

bool XPathRegex::search(std::string_view text) const {
  pcre2_match_data* data = pcre2_match_data_create_from_pattern(impl_->code, nullptr);
  int rc = pcre2_match(impl_->code, reinterpret_cast<PCRE2_SPTR>(text.data()), text.size(), 0, 0,
                       data, nullptr);
  pcre2_match_data_free(data);
  return rc >= 0;
}

std::optional<std::string> XPathRegex::replace(std::string_view text,
                                               std::string_view replacement) const {
  // An empty match is an error in XPath's fn:replace.
  pcre2_match_data* data = pcre2_match_data_create_from_pattern(impl_->code, nullptr);
  int rc = pcre2_match(impl_->code, reinterpret_cast<PCRE2_SPTR>(""), 0, 0, 0, data, nullptr);
  pcre2_match_data_free(data);
  if (rc >= 0) return std::nullopt;
  // XPath writes groups as $1 and a literal dollar as \$; PCRE2's extended substitution
  // reads $1 too, and \$ is an escaped dollar there as well.
  std::string out(text.size() * 2 + 64, '\0');
  std::uint32_t options = PCRE2_SUBSTITUTE_GLOBAL | PCRE2_SUBSTITUTE_OVERFLOW_LENGTH |
                          PCRE2_SUBSTITUTE_UNSET_EMPTY |
                          (impl_->literal ? PCRE2_SUBSTITUTE_LITERAL : PCRE2_SUBSTITUTE_EXTENDED);
  for (int attempt = 0; attempt < 2; ++attempt) {
    PCRE2_SIZE size = out.size();
    rc = pcre2_substitute(impl_->code, reinterpret_cast<PCRE2_SPTR>(text.data()), text.size(), 0,
                          options, nullptr, nullptr,
                          reinterpret_cast<PCRE2_SPTR>(replacement.data()), replacement.size(),
                          reinterpret_cast<PCRE2_UCHAR*>(out.data()), &size);
    if (rc == PCRE2_ERROR_NOMEMORY) {
      out.resize(size + 1);
      continue;
    }
    if (rc < 0) return std::nullopt;
    out.resize(size);
    return out;
  }
  return std::nullopt;
}

}  // namespace ontoplan::sparql::detail
