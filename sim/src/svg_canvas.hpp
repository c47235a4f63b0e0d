#pragma once
// The SVG elements the mission report draws, each text with its own position, size and anchor
// written out (so that a reader of the file can tell where every label lies).
#include <sstream>
#include <string>
#include <string_view>

namespace ontoplan::sim::detail {

/// Colour-blind-safe colours (Okabe and Ito, 2008).
namespace palette {
inline constexpr const char* kOrange = "#E69F00";
inline constexpr const char* kSkyBlue = "#56B4E9";
inline constexpr const char* kGreen = "#009E73";
inline constexpr const char* kYellow = "#F0E442";
inline constexpr const char* kBlue = "#0072B2";
inline constexpr const char* kVermillion = "#D55E00";
inline constexpr const char* kPurple = "#CC79A7";
inline constexpr const char* kBlack = "#000000";
}  // namespace palette

/// An SVG document being written, with the few shapes the report needs.
class Canvas {
 public:
  enum class Anchor { Start, Middle, End };
  void text(double x, double y, std::string_view text, double size, Anchor anchor = Anchor::Start,
            std::string_view fill = "#222", std::string_view extra = {});
  void line(double x1, double y1, double x2, double y2, std::string_view stroke, double width,
            std::string_view dash = {});
  void rect(double x, double y, double w, double h, std::string_view fill,
            std::string_view stroke = "none", double strokeWidth = 0, std::string_view title = {});
  void circle(double cx, double cy, double r, std::string_view fill, std::string_view stroke,
              double strokeWidth, std::string_view dash = {});
  void cross(double x, double y, double half, std::string_view stroke);
  /// Raw markup (a polyline, a group).
  std::ostringstream& raw() { return out_; }
  std::string document(double width, double height) const;

 private:
  std::ostringstream out_;
};

/// The attribute that marks an axis's tick label.
inline constexpr const char* kTickClass = "class=\"tick\"";

/// A number with at most two decimals, for coordinates.
std::string num(double v);

}  // namespace ontoplan::sim::detail
