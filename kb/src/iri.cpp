#include "ontoplan/kb/iri.hpp"

#include <cctype>
#include <optional>

namespace ontoplan::kb {

namespace {

/// The five parts of an IRI reference (RFC 3986, appendix B); absent parts are nullopt.
struct Parts {
  std::optional<std::string_view> scheme, authority;
  std::string_view path;
  std::optional<std::string_view> query, fragment;
};

Parts split(std::string_view s) {
  Parts p;
  if (hasScheme(s)) {
    const auto colon = s.find(':');
    p.scheme = s.substr(0, colon);
    s.remove_prefix(colon + 1);
  }
  if (s.starts_with("//")) {
    s.remove_prefix(2);
    const auto end = s.find_first_of("/?#");
    p.authority = s.substr(0, end);
    s.remove_prefix(end == std::string_view::npos ? s.size() : end);
  }
  const auto pathEnd = s.find_first_of("?#");
  p.path = s.substr(0, pathEnd);
  s.remove_prefix(pathEnd == std::string_view::npos ? s.size() : pathEnd);
  if (s.starts_with('?')) {
    const auto end = s.find('#');
    p.query = s.substr(1, end == std::string_view::npos ? std::string_view::npos : end - 1);
    s.remove_prefix(end == std::string_view::npos ? s.size() : end);
  }
  if (s.starts_with('#')) p.fragment = s.substr(1);
  return p;
}

// RFC 3986, 5.2.4.
std::string removeDotSegments(std::string_view in) {
  std::string out;
  while (!in.empty()) {
    if (in.starts_with("../")) {
      in.remove_prefix(3);
    } else if (in.starts_with("./")) {
      in.remove_prefix(2);
    } else if (in.starts_with("/./")) {
      in.remove_prefix(2);
    } else if (in == "/.") {
      in = "/";
    } else if (in.starts_with("/../") || in == "/..") {
      in = in.size() == 3 ? std::string_view("/") : in.substr(3);
      const auto slash = out.rfind('/');
      out.erase(slash == std::string::npos ? 0 : slash);
    } else if (in == "." || in == "..") {
      in = {};
    } else {
      const auto next = in.find('/', in.starts_with('/') ? 1 : 0);
      out += in.substr(0, next);
      in.remove_prefix(next == std::string_view::npos ? in.size() : next);
    }
  }
  return out;
}

}  // namespace

bool hasScheme(std::string_view ref) {
  if (ref.empty() || !std::isalpha(static_cast<unsigned char>(ref[0]))) return false;
  for (char c : ref) {
    if (c == ':') return true;
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.')
      return false;
  }
  return false;
}

std::string resolveIri(std::string_view base, std::string_view ref) {
  if (hasScheme(ref)) return std::string(ref);
  const Parts b = split(base), r = split(ref);
  std::string out(b.scheme.value_or(""));
  out += ':';
  std::optional<std::string_view> query;
  std::string path;
  if (r.authority) {
    out += "//";
    out += *r.authority;
    path = removeDotSegments(r.path);
    query = r.query;
  } else {
    if (b.authority) {
      out += "//";
      out += *b.authority;
    }
    if (r.path.empty()) {
      path = b.path;
      query = r.query ? r.query : b.query;
    } else {
      if (r.path.starts_with('/')) {
        path = removeDotSegments(r.path);
      } else {
        // Merge (5.2.3): the base's path up to its last '/', or "/" after an authority.
        std::string merged;
        if (b.authority && b.path.empty()) {
          merged = "/";
        } else {
          const auto slash = b.path.rfind('/');
          if (slash != std::string_view::npos) merged = b.path.substr(0, slash + 1);
        }
        merged += r.path;
        path = removeDotSegments(merged);
      }
      query = r.query;
    }
  }
  out += path;
  if (query) {
    out += '?';
    out += *query;
  }
  if (r.fragment) {
    out += '#';
    out += *r.fragment;
  }
  return out;
}

}  // namespace ontoplan::kb
