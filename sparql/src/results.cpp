// The W3C result formats: SPARQL 1.1 Query Results JSON Format, XML Format, CSV and TSV.
#include "ontoplan/sparql/results.hpp"

#include <ostream>

#include "ontoplan/kb/term.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::sparql {

namespace {

// N-Triples' string escapes (\" \\ \n \r \t and \uXXXX for the other controls) are JSON's too.
std::string jsonString(std::string_view s) {
  std::string out = "\"";
  kb::appendEscaped(out, s);
  return out + "\"";
}

std::string xmlText(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void json(const QueryResult& r, std::ostream& out) {
  out << "{\n  \"head\": {";
  if (r.form == Query::Form::Ask) {
    out << "},\n  \"boolean\": " << (r.boolean ? "true" : "false") << "\n}\n";
    return;
  }
  out << " \"vars\": [";
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    out << (i ? ", " : " ") << jsonString(r.columns[i]);
  out << " ] },\n  \"results\": { \"bindings\": [";
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    out << (k ? ",\n" : "\n") << "    {";
    bool first = true;
    for (std::size_t i = 0; i < r.columns.size(); ++i) {
      const auto& cell = r.rows[k][i];
      if (!cell) continue;
      out << (first ? " " : ", ") << jsonString(r.columns[i]) << ": { \"type\": ";
      first = false;
      if (cell->isIri()) {
        out << "\"uri\", \"value\": " << jsonString(cell->value);
      } else if (cell->isBlank()) {
        out << "\"bnode\", \"value\": " << jsonString(cell->value);
      } else {
        out << "\"literal\", \"value\": " << jsonString(cell->value);
        if (!cell->lang.empty())
          out << ", \"xml:lang\": " << jsonString(cell->lang);
        else if (cell->datatype != kb::vocab::kXsdString)
          out << ", \"datatype\": " << jsonString(cell->datatype);
      }
      out << " }";
    }
    out << " }";
  }
  out << "\n  ] }\n}\n";
}

void xml(const QueryResult& r, std::ostream& out) {
  out << "<?xml version=\"1.0\"?>\n<sparql xmlns=\"http://www.w3.org/2005/sparql-results#\">\n"
         "  <head>\n";
  for (const auto& c : r.columns) out << "    <variable name=\"" << xmlText(c) << "\"/>\n";
  out << "  </head>\n";
  if (r.form == Query::Form::Ask) {
    out << "  <boolean>" << (r.boolean ? "true" : "false") << "</boolean>\n</sparql>\n";
    return;
  }
  out << "  <results>\n";
  for (const auto& row : r.rows) {
    out << "    <result>\n";
    for (std::size_t i = 0; i < r.columns.size(); ++i) {
      const auto& cell = row[i];
      if (!cell) continue;
      out << "      <binding name=\"" << xmlText(r.columns[i]) << "\">";
      if (cell->isIri()) {
        out << "<uri>" << xmlText(cell->value) << "</uri>";
      } else if (cell->isBlank()) {
        out << "<bnode>" << xmlText(cell->value) << "</bnode>";
      } else {
        out << "<literal";
        if (!cell->lang.empty())
          out << " xml:lang=\"" << xmlText(cell->lang) << "\"";
        else if (cell->datatype != kb::vocab::kXsdString)
          out << " datatype=\"" << xmlText(cell->datatype) << "\"";
        out << ">" << xmlText(cell->value) << "</literal>";
      }
      out << "</binding>\n";
    }
    out << "    </result>\n";
  }
  out << "  </results>\n</sparql>\n";
}

std::string csvField(const std::optional<kb::Term>& cell) {
  if (!cell) return "";
  std::string v = cell->isBlank() ? "_:" + cell->value : cell->value;
  if (v.find_first_of(",\"\n\r") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string tsvField(const std::optional<kb::Term>& cell) {
  if (!cell) return "";
  if (cell->isLiteral()) {
    // Numbers as in Turtle when their form is canonical; other literals in N-Triples form.
    if ((cell->datatype == kb::vocab::kXsdInteger || cell->datatype == kb::vocab::kXsdDecimal ||
         cell->datatype == kb::vocab::kXsdDouble) &&
        cell->number())
      return cell->value;
  }
  return cell->toNTriples();
}

void delimited(const QueryResult& r, std::ostream& out, bool tsv) {
  const char* sep = tsv ? "\t" : ",";
  const char* eol = tsv ? "\n" : "\r\n";
  if (r.form == Query::Form::Ask) {
    out << (tsv ? "?_askResult" : "_askResult") << eol << (r.boolean ? "true" : "false") << eol;
    return;
  }
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    out << (i ? sep : "") << (tsv ? "?" : "") << r.columns[i];
  out << eol;
  for (const auto& row : r.rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      out << (i ? sep : "") << (tsv ? tsvField(row[i]) : csvField(row[i]));
    out << eol;
  }
}

}  // namespace

std::optional<ResultFormat> resultFormatNamed(std::string_view name) {
  if (name == "json") return ResultFormat::Json;
  if (name == "xml") return ResultFormat::Xml;
  if (name == "csv") return ResultFormat::Csv;
  if (name == "tsv") return ResultFormat::Tsv;
  if (name == "nt" || name == "ntriples") return ResultFormat::NTriples;
  return std::nullopt;
}

void writeResult(const QueryResult& r, ResultFormat format, std::ostream& out) {
  if (r.form == Query::Form::Construct || r.form == Query::Form::Describe) {
    for (const auto& t : r.triples)
      out << t[0].toNTriples() << ' ' << t[1].toNTriples() << ' ' << t[2].toNTriples() << " .\n";
    return;
  }
  switch (format) {
    case ResultFormat::Json:
      return json(r, out);
    case ResultFormat::Xml:
      return xml(r, out);
    case ResultFormat::Csv:
      return delimited(r, out, false);
    case ResultFormat::Tsv:
    case ResultFormat::NTriples:
      return delimited(r, out, true);
  }
}

}  // namespace ontoplan::sparql
