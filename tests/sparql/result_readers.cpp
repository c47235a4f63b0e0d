// Small readers for the W3C result formats, enough for the files of the test suites.
#include "result_readers.hpp"

#include <cctype>
#include <cstdio>
#include <sstream>

#include "ontoplan/kb/term.hpp"

namespace ontoplan::test {

namespace {

std::string decodeEntities(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    auto end = s.find(';', i);
    if (end == std::string::npos) {
      out += s[i];
      continue;
    }
    std::string e = s.substr(i + 1, end - i - 1);
    if (e == "lt")
      out += '<';
    else if (e == "gt")
      out += '>';
    else if (e == "amp")
      out += '&';
    else if (e == "quot")
      out += '"';
    else if (e == "apos")
      out += '\'';
    else if (!e.empty() && e[0] == '#') {
      unsigned long cp =
          e[1] == 'x' ? std::stoul(e.substr(2), nullptr, 16) : std::stoul(e.substr(1));
      kb::appendUtf8(out, static_cast<std::uint32_t>(cp));
    } else {
      out += "&" + e + ";";
    }
    i = end;
  }
  return out;
}

// One XML element: its name, attributes and, for leaf elements, text.
struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;
  std::vector<Element> children;
};

class Xml {
 public:
  explicit Xml(const std::string& t) : t_(t) {}
  std::optional<Element> document() {
    while (true) {
      skip();
      if (t_.compare(i_, 2, "<?") == 0 || t_.compare(i_, 4, "<!--") == 0) {
        auto e = t_.find(t_.compare(i_, 2, "<?") == 0 ? "?>" : "-->", i_);
        if (e == std::string::npos) return std::nullopt;
        i_ = e + 2;
        continue;
      }
      break;
    }
    return element();
  }

 private:
  void skip() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  std::optional<Element> element() {
    if (i_ >= t_.size() || t_[i_] != '<') return std::nullopt;
    ++i_;
    Element e;
    while (i_ < t_.size() && !std::isspace(static_cast<unsigned char>(t_[i_])) && t_[i_] != '>' &&
           t_[i_] != '/')
      e.name += t_[i_++];
    auto colon = e.name.find(':');
    if (colon != std::string::npos && e.name.substr(0, colon) != "xml")
      e.name = e.name.substr(colon + 1);
    while (true) {
      skip();
      if (i_ >= t_.size()) return std::nullopt;
      if (t_[i_] == '/') {
        i_ += 2;
        return e;
      }
      if (t_[i_] == '>') {
        ++i_;
        break;
      }
      std::string key;
      while (i_ < t_.size() && t_[i_] != '=' && !std::isspace(static_cast<unsigned char>(t_[i_])))
        key += t_[i_++];
      skip();
      ++i_;  // =
      skip();
      char q = t_[i_++];
      auto end = t_.find(q, i_);
      e.attrs[key] = decodeEntities(t_.substr(i_, end - i_));
      i_ = end + 1;
    }
    std::string text;
    while (i_ < t_.size()) {
      if (t_.compare(i_, 4, "<!--") == 0) {
        i_ = t_.find("-->", i_) + 3;
        continue;
      }
      if (t_.compare(i_, 2, "</") == 0) {
        i_ = t_.find('>', i_) + 1;
        e.text = decodeEntities(text);
        return e;
      }
      if (t_[i_] == '<') {
        auto child = element();
        if (!child) return std::nullopt;
        e.children.push_back(std::move(*child));
        continue;
      }
      text += t_[i_++];
    }
    return std::nullopt;
  }
  const std::string& t_;
  std::size_t i_ = 0;
};

std::string termOf(const std::string& kind, const std::string& value,
                   const std::map<std::string, std::string>& attrs) {
  if (kind == "uri") return kb::Term::iri(value).toNTriples();
  if (kind == "bnode") return "_:";
  auto dt0 = attrs.find("datatype");
  if (dt0 != attrs.end()) return canonicalTerm(kb::Term::literal(value, dt0->second));
  auto lang = attrs.find("xml:lang");
  if (lang != attrs.end()) {
    std::string l = lang->second;
    for (auto& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return kb::Term::langLiteral(value, l).toNTriples();
  }
  auto dt = attrs.find("datatype");
  return kb::Term::literal(value, dt == attrs.end() ? std::string() : dt->second).toNTriples();
}

// A minimal JSON value.
struct Json {
  enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
  bool b = false;
  std::string s;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;
  const Json* get(const std::string& k) const {
    for (const auto& [key, v] : members)
      if (key == k) return &v;
    return nullptr;
  }
};

class JsonReader {
 public:
  explicit JsonReader(const std::string& t) : t_(t) {}
  std::optional<Json> value() {
    skip();
    if (i_ >= t_.size()) return std::nullopt;
    Json j;
    char c = t_[i_];
    if (c == '{') {
      ++i_;
      j.kind = Json::Kind::Object;
      skip();
      if (t_[i_] == '}') {
        ++i_;
        return j;
      }
      while (true) {
        skip();
        auto k = string();
        if (!k) return std::nullopt;
        skip();
        ++i_;  // :
        auto v = value();
        if (!v) return std::nullopt;
        j.members.emplace_back(*k, std::move(*v));
        skip();
        if (t_[i_] == ',') {
          ++i_;
          continue;
        }
        if (t_[i_] == '}') {
          ++i_;
          return j;
        }
        return std::nullopt;
      }
    }
    if (c == '[') {
      ++i_;
      j.kind = Json::Kind::Array;
      skip();
      if (t_[i_] == ']') {
        ++i_;
        return j;
      }
      while (true) {
        auto v = value();
        if (!v) return std::nullopt;
        j.items.push_back(std::move(*v));
        skip();
        if (t_[i_] == ',') {
          ++i_;
          continue;
        }
        if (t_[i_] == ']') {
          ++i_;
          return j;
        }
        return std::nullopt;
      }
    }
    if (c == '"') {
      auto s = string();
      if (!s) return std::nullopt;
      j.kind = Json::Kind::String;
      j.s = *s;
      return j;
    }
    if (t_.compare(i_, 4, "true") == 0) {
      i_ += 4;
      j.kind = Json::Kind::Bool;
      j.b = true;
      return j;
    }
    if (t_.compare(i_, 5, "false") == 0) {
      i_ += 5;
      j.kind = Json::Kind::Bool;
      return j;
    }
    if (t_.compare(i_, 4, "null") == 0) {
      i_ += 4;
      return j;
    }
    j.kind = Json::Kind::Number;
    while (i_ < t_.size() && (std::isdigit(static_cast<unsigned char>(t_[i_])) || t_[i_] == '-' ||
                              t_[i_] == '.' || t_[i_] == 'e' || t_[i_] == 'E' || t_[i_] == '+'))
      j.s += t_[i_++];
    return j;
  }

 private:
  void skip() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  std::optional<std::string> string() {
    if (t_[i_] != '"') return std::nullopt;
    ++i_;
    std::string out;
    while (i_ < t_.size() && t_[i_] != '"') {
      if (t_[i_] == '\\') {
        char e = t_[++i_];
        switch (e) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'r':
            out += '\r';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'u': {
            unsigned cp = static_cast<unsigned>(std::stoul(t_.substr(i_ + 1, 4), nullptr, 16));
            i_ += 4;
            kb::appendUtf8(out, cp);
            break;
          }
          default:
            out += e;
        }
        ++i_;
        continue;
      }
      out += t_[i_++];
    }
    ++i_;
    return out;
  }
  const std::string& t_;
  std::size_t i_ = 0;
};

}  // namespace

std::string canonicalTerm(const kb::Term& t) {
  if (t.isBlank()) return "_:";
  if (t.isLiteral() && kb::isNumericDatatype(t.datatype))
    if (auto n = t.number()) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.15g", n->asDouble());
      return std::string("num:") + buf + "^^" + t.datatype;
    }
  return t.toNTriples();
}

std::optional<ExpectedResult> readSrx(const std::string& text) {
  auto doc = Xml(text).document();
  if (!doc || doc->name != "sparql") return std::nullopt;
  ExpectedResult r;
  for (const auto& part : doc->children) {
    if (part.name == "head")
      for (const auto& v : part.children)
        if (v.name == "variable") r.variables.push_back(v.attrs.at("name"));
    if (part.name == "boolean") {
      r.isBoolean = true;
      r.boolean = part.text.find("true") != std::string::npos;
    }
    if (part.name == "results")
      for (const auto& res : part.children) {
        Solution s;
        for (const auto& b : res.children) {
          if (b.name != "binding" || b.children.empty()) continue;
          const Element& v = b.children.front();
          s[b.attrs.at("name")] = termOf(v.name, v.text, v.attrs);
        }
        r.solutions.push_back(std::move(s));
      }
  }
  return r;
}

std::optional<ExpectedResult> readSrj(const std::string& text) {
  auto doc = JsonReader(text).value();
  if (!doc || doc->kind != Json::Kind::Object) return std::nullopt;
  ExpectedResult r;
  if (const Json* h = doc->get("head"))
    if (const Json* vars = h->get("vars"))
      for (const auto& v : vars->items) r.variables.push_back(v.s);
  if (const Json* b = doc->get("boolean")) {
    r.isBoolean = true;
    r.boolean = b->b;
    return r;
  }
  const Json* res = doc->get("results");
  const Json* bindings = res ? res->get("bindings") : nullptr;
  if (!bindings) return std::nullopt;
  for (const auto& row : bindings->items) {
    Solution s;
    for (const auto& [name, v] : row.members) {
      std::map<std::string, std::string> attrs;
      if (const Json* l = v.get("xml:lang")) attrs["xml:lang"] = l->s;
      if (const Json* d = v.get("datatype")) attrs["datatype"] = d->s;
      std::string kind = v.get("type") ? v.get("type")->s : "literal";
      if (kind == "typed-literal") kind = "literal";
      s[name] = termOf(kind, v.get("value") ? v.get("value")->s : "", attrs);
    }
    r.solutions.push_back(std::move(s));
  }
  return r;
}

std::optional<ExpectedResult> readTsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return std::nullopt;
  ExpectedResult r;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : l) {
      if (c == '\t') {
        out.push_back(cur);
        cur.clear();
      } else if (c != '\r') {
        cur += c;
      }
    }
    out.push_back(cur);
    return out;
  };
  for (auto& v : split(line)) r.variables.push_back(v.empty() ? v : v.substr(1));
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto cells = split(line);
    Solution s;
    for (std::size_t i = 0; i < cells.size() && i < r.variables.size(); ++i) {
      std::string c = cells[i];
      if (c.empty()) continue;
      auto typed = c.find("\"^^<");
      if (c.rfind("_:", 0) == 0) {
        c = "_:";
      } else if (c[0] == '"' && typed != std::string::npos && c.back() == '>') {
        c = canonicalTerm(
            kb::Term::literal(c.substr(1, typed - 1), c.substr(typed + 4, c.size() - typed - 5)));
      } else if (std::isdigit(static_cast<unsigned char>(c[0])) || c[0] == '-' || c[0] == '+') {
        bool dbl = c.find_first_of("eE") != std::string::npos,
             dec = c.find('.') != std::string::npos;
        c = canonicalTerm(kb::Term::literal(c, dbl   ? "http://www.w3.org/2001/XMLSchema#double"
                                               : dec ? "http://www.w3.org/2001/XMLSchema#decimal"
                                                     : "http://www.w3.org/2001/XMLSchema#integer"));
      }
      s[r.variables[i]] = c;
    }
    r.solutions.push_back(std::move(s));
  }
  return r;
}

}  // namespace ontoplan::test
