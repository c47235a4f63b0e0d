#include "svg_canvas.hpp"

#include "svg_layout.hpp"

namespace ontoplan::sim::detail {

std::string num(double v) {
  return trimmed(v, 2);
}

void Canvas::text(double x, double y, std::string_view text, double size, Anchor anchor,
                  std::string_view fill, std::string_view extra) {
  const char* a = anchor == Anchor::Start ? "start" : anchor == Anchor::Middle ? "middle" : "end";
  out_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-size=\"" << num(size)
       << "\" text-anchor=\"" << a << "\" fill=\"" << fill << "\"";
  if (!extra.empty()) out_ << ' ' << extra;
  out_ << '>' << xmlEscape(text) << "</text>\n";
}

void Canvas::line(double x1, double y1, double x2, double y2, std::string_view stroke, double width,
                  std::string_view dash) {
  out_ << "<line x1=\"" << num(x1) << "\" y1=\"" << num(y1) << "\" x2=\"" << num(x2) << "\" y2=\""
       << num(y2) << "\" stroke=\"" << stroke << "\" stroke-width=\"" << num(width) << "\"";
  if (!dash.empty()) out_ << " stroke-dasharray=\"" << dash << "\"";
  out_ << "/>\n";
}

void Canvas::rect(double x, double y, double w, double h, std::string_view fill,
                  std::string_view stroke, double strokeWidth, std::string_view title) {
  out_ << "<rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\"" << num(w) << "\" height=\""
       << num(h) << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\""
       << num(strokeWidth) << "\"";
  if (title.empty()) {
    out_ << "/>\n";
  } else {
    out_ << "><title>" << xmlEscape(title) << "</title></rect>\n";
  }
}

void Canvas::circle(double cx, double cy, double r, std::string_view fill, std::string_view stroke,
                    double strokeWidth, std::string_view dash) {
  out_ << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\"" << num(r) << "\" fill=\""
       << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"" << num(strokeWidth) << "\"";
  if (!dash.empty()) out_ << " stroke-dasharray=\"" << dash << "\"";
  out_ << "/>\n";
}

void Canvas::cross(double x, double y, double half, std::string_view stroke) {
  line(x - half, y, x + half, y, stroke, 1.5);
  line(x, y - half, x, y + half, stroke, 1.5);
}

std::string Canvas::document(double width, double height) const {
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << ' ' << num(height)
      << "\" font-family=\"DejaVu Sans, Verdana, sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << out_.str() << "</svg>\n";
  return svg.str();
}

}  // namespace ontoplan::sim::detail
