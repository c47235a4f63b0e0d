#include "svg_layout.hpp"

#include <cmath>
#include <cstdio>

namespace ontoplan::sim::detail {

double textWidth(std::string_view text, double fontSize) {
  std::size_t chars = 0;
  for (unsigned char c : text) chars += (c & 0xC0) != 0x80;  // UTF-8 continuation bytes
  return 0.62 * fontSize * static_cast<double>(chars);
}

double roundStep(double span, int maxTicks) {
  if (!(span > 0) || maxTicks < 2) return 1;
  const double raw = span / (maxTicks - 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) return m * power;
  return 10 * power;
}

std::vector<double> roundTicks(double from, double to, int maxTicks) {
  const double step = roundStep(to - from, maxTicks);
  std::vector<double> ticks;
  for (double k = std::ceil(from / step - 1e-9); k * step <= to + 1e-9 * step; k += 1)
    ticks.push_back(k * step == 0 ? 0.0 : k * step);
  return ticks;
}

std::string tickLabel(double v) {
  return trimmed(v, 6);
}

std::string trimmed(double v, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  std::string s = buffer;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string xmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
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

std::string fitted(const std::string& text, double width, double fontSize) {
  if (textWidth(text, fontSize) <= width) return text;
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80 &&
        textWidth(out + "...", fontSize) + 0.62 * fontSize > width)
      break;
    out += text[i];
  }
  return out + "...";
}

}  // namespace ontoplan::sim::detail
