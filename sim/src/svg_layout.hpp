#pragma once
// Layout arithmetic for the mission report: round tick values, text extents estimated from the
// font size, and XML escaping.
#include <string>
#include <string_view>
#include <vector>

namespace ontoplan::sim::detail {

/// A width that no sans-serif rendering of `text` at `fontSize` px exceeds by much: 0.62 em per
/// character (DejaVu Sans, the widest common default, averages about 0.55 em).
double textWidth(std::string_view text, double fontSize);

/// Tick values covering [from, to], at a round step (1, 2 or 5 times a power of ten) chosen so
/// that there are at most `maxTicks` of them.
std::vector<double> roundTicks(double from, double to, int maxTicks);
/// The round step roundTicks uses.
double roundStep(double span, int maxTicks);
/// A tick value written without trailing zeros ("5", "2.5", "0.25").
std::string tickLabel(double v);
/// `v` with at most `decimals` decimals, without trailing zeros ("-0" is "0").
std::string trimmed(double v, int decimals);

/// `text` with &, <, >, " escaped for XML.
std::string xmlEscape(std::string_view text);

/// The part of `text` that fits in `width` px at `fontSize`, ending in "..." when cut.
std::string fitted(const std::string& text, double width, double fontSize);

}  // namespace ontoplan::sim::detail
