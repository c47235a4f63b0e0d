#define PCRE2_CODE_UNIT_WIDTH 8
#include "ontoplan/rules/java_regex.hpp"

#include <pcre2.h>

namespace ontoplan::rules {

struct JavaRegex::Impl {
  pcre2_code* code = nullptr;
  std::uint32_t groups = 0;
  ~Impl() { pcre2_code_free(code); }
};

JavaRegex::JavaRegex(std::string_view pattern) : impl_(std::make_unique<Impl>()) {
  int error = 0;
  PCRE2_SIZE offset = 0;
  // UTF: patterns and texts are UTF-8 as the store keeps them; MATCH_INVALID_UTF: a text that is
  // not valid UTF-8 simply fails to match. Anchored at both ends: Java's String.matches.
  impl_->code =
      pcre2_compile(reinterpret_cast<PCRE2_SPTR>(pattern.data()), pattern.size(),
                    PCRE2_UTF | PCRE2_MATCH_INVALID_UTF | PCRE2_ANCHORED | PCRE2_ENDANCHORED,
                    &error, &offset, nullptr);
  if (!impl_->code) {
    PCRE2_UCHAR message[256];
    pcre2_get_error_message(error, message, sizeof message);
    std::size_t chars = 0;  // the byte offset in characters
    for (std::size_t i = 0; i < offset && i < pattern.size(); ++i)
      chars += (static_cast<unsigned char>(pattern[i]) & 0xC0) != 0x80;
    throw RegexError(chars, reinterpret_cast<const char*>(message));
  }
  pcre2_pattern_info(impl_->code, PCRE2_INFO_CAPTURECOUNT, &impl_->groups);
}

JavaRegex::~JavaRegex() = default;
JavaRegex::JavaRegex(JavaRegex&&) noexcept = default;
JavaRegex& JavaRegex::operator=(JavaRegex&&) noexcept = default;

std::size_t JavaRegex::groupCount() const {
  return impl_->groups;
}

bool JavaRegex::matches(std::string_view text, std::vector<std::string>* groups) const {
  pcre2_match_data* data = pcre2_match_data_create_from_pattern(impl_->code, nullptr);
  if (!data) throw std::bad_alloc();
  const int rc = pcre2_match(impl_->code, reinterpret_cast<PCRE2_SPTR>(text.data()), text.size(), 0,
                             0, data, nullptr);
  if (rc < 0 && rc != PCRE2_ERROR_NOMATCH) {
    pcre2_match_data_free(data);
    PCRE2_UCHAR message[256];
    pcre2_get_error_message(rc, message, sizeof message);
    throw std::runtime_error(std::string("regex: ") + reinterpret_cast<const char*>(message));
  }
  if (rc >= 0 && groups) {
    groups->assign(impl_->groups, std::string());
    const PCRE2_SIZE* ovector = pcre2_get_ovector_pointer(data);
    for (std::uint32_t g = 1; g <= impl_->groups && static_cast<int>(g) < rc; ++g)
      if (ovector[2 * g] != PCRE2_UNSET)
        (*groups)[g - 1] =
            std::string(text.substr(ovector[2 * g], ovector[2 * g + 1] - ovector[2 * g]));
  }
  pcre2_match_data_free(data);
  return rc >= 0;
}

}  // namespace ontoplan::rules
