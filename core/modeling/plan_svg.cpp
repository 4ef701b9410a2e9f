#include "core/modeling/plan_svg.h"

#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>

#include "core/common/text_file.h"
#include "core/common/xml_text.h"

namespace cicerone::modeling {
namespace {

constexpr double kPixelsPerInch = 96.0;  // the CSS pixel, which SVG viewers assume
constexpr double kLineHeight = 18.0;     // px, title block
constexpr double kMinWidth = 420.0;      // px: room for the title block's longest line

/// An SVG writer that keeps the numbers short (0.01 px is far below anything visible).
class SvgStream {
 public:
  SvgStream() {
    out_.imbue(std::locale::classic());  // a decimal point whatever the application's locale
    out_.setf(std::ios::fixed);
    out_.precision(2);
  }
  template <typename T>
  SvgStream& operator<<(const T& v) {
    out_ << v;
    return *this;
  }
  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
            const std::string& attributes = {}) {
    out_ << "<line x1=\"" << a.x() << "\" y1=\"" << a.y() << "\" x2=\"" << b.x() << "\" y2=\""
         << b.y() << '"' << (attributes.empty() ? "" : " ") << attributes << "/>\n";
  }
  void text(const Eigen::Vector2d& at, const std::string& text, const std::string& attributes) {
    out_ << "<text x=\"" << at.x() << "\" y=\"" << at.y() << "\" " << attributes << '>'
         << escapeXml(text) << "</text>\n";
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

/// The architect's door symbol: the leaf, open at right angles from the hinge at `a`, and the
/// quarter circle it sweeps to `b`. Drawn on the page, so the y flip is already done.
void doorMark(SvgStream& svg, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d along = b - a;
  const double r = along.norm();
  if (r < 1e-6) return;
  const Eigen::Vector2d leaf = a + Eigen::Vector2d(-along.y(), along.x());
  // On the page (y down) a positive cross product turns the way SVG's sweep flag 1 does.
  const Eigen::Vector2d u = leaf - a, v = b - a;
  const int sweep = u.x() * v.y() - u.y() * v.x() > 0 ? 1 : 0;
  svg << "<path class=\"door\" d=\"M " << a.x() << ' ' << a.y() << " L " << leaf.x() << ' '
      << leaf.y() << " A " << r << ' ' << r << " 0 0 " << sweep << ' ' << b.x() << ' ' << b.y()
      << "\"/>\n";
}

std::vector<Eigen::Vector2d> markPositions(const std::vector<PlanMark>& marks) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& m : marks) out.push_back(m.position);
  return out;
}

std::string formatLength(double metres) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << metres << " m";
  return s.str();
}

}  // namespace

int roundPrintScale(double pixels_per_metre) {
  // 1 m of the map is pixels_per_metre / 96 inches on paper at 100 %.
  const double screen = 1000.0 / (pixels_per_metre / kPixelsPerInch * 25.4);
  int best = 1;
  for (int s : {1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 2500, 5000, 10000})
    if (std::abs(std::log(s / screen)) < std::abs(std::log(best / screen))) best = s;
  return best;
}

std::string floorPlanToSvg(const FloorPlan& plan, const SvgOptions& options) {
  const PlanFrame frame =
      planFrame(plan, options.pixels_per_metre, options.margin, markPositions(options.marks));
  const double k = frame.pixels_per_metre;
  auto at = [&](const Eigen::Vector2d& p) { return frame.toPixel(p); };
  const int scale = options.scale > 0 ? options.scale : roundPrintScale(k);

  std::vector<std::string> block;  // the title block's lines after the title
  if (!options.date.empty()) block.push_back("Date: " + options.date);
  block.push_back("Scale 1:" + std::to_string(scale) + " printed at 100 %; scale bar " +
                  formatLength(frame.scaleBar()));
  block.push_back("Map frame: x to the right, y up (not geographic north)");
  const double block_height = kLineHeight * double(block.size() + 1) + 16.0;
  const double width = std::max(frame.width(), kMinWidth);
  const double height = frame.height() + block_height;
  // Width and height in millimetres make the print scale exact; the drawing's units are px.
  const double mm_per_px = 1000.0 / k / scale;

  SvgStream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width * mm_per_px
      << "mm\" height=\"" << height * mm_per_px << "mm\" viewBox=\"0 0 " << width << ' ' << height
      << "\">\n";
  const std::string title = options.title.empty() ? "Floor plan" : options.title;
  svg << "<title>" << escapeXml(title) << "</title>\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";

  svg << "<g id=\"openings\" stroke=\"#9aa0a6\" stroke-width=\"1.2\" fill=\"none\">\n";
  for (const auto& o : plan.openings) doorMark(svg, at(o.a), at(o.b));
  svg << "</g>\n<g id=\"walls\" stroke=\"#202124\" stroke-width=\"" << std::max(2.0, 0.1 * k)
      << "\" stroke-linecap=\"square\">\n";
  for (const auto& w : plan.walls)
    svg.line(at(w.a), at(w.b), "class=\"wall\" id=\"wall-" + std::to_string(w.id) + '"');
  svg << "</g>\n<g id=\"corners\" fill=\"#d93025\">\n";
  for (const auto& c : plan.corners) {
    const Eigen::Vector2d p = at(c.position);
    svg << "<circle cx=\"" << p.x() << "\" cy=\"" << p.y() << "\" r=\"" << std::max(2.0, 0.06 * k)
        << "\"/>\n";
  }
  svg << "</g>\n<g id=\"marks\" font-family=\"sans-serif\" font-size=\"13\">\n";
  for (const auto& m : options.marks) {
    const Eigen::Vector2d p = at(m.position);
    const bool place = m.kind == PlanMark::Kind::Place;
    svg << "<circle class=\"" << (place ? "place" : "waypoint") << "\" cx=\"" << p.x() << "\" cy=\""
        << p.y() << "\" r=\"" << (place ? std::max(4.0, 0.12 * k) : 2.5) << "\" fill=\""
        << (place ? "#1a73e8" : "#9aa0a6") << "\"/>\n";
    // A white halo keeps a label readable where it crosses a wall.
    if (place && !m.label.empty())
      svg.text(p + Eigen::Vector2d(std::max(4.0, 0.12 * k) + 3, 4.5), m.label,
               "class=\"mark-label\" fill=\"#174ea6\" stroke=\"#ffffff\" stroke-width=\"3\" "
               "paint-order=\"stroke\"");
  }
  svg << "</g>\n";

  // Scale bar in the band below the walls, with ticks at its ends.
  const Eigen::Vector2d b0 = at(frame.scaleBarStart()),
                        b1 = at(frame.scaleBarStart() + Eigen::Vector2d(frame.scaleBar(), 0));
  svg << "<g id=\"scale-bar\" stroke=\"#202124\" stroke-width=\"2\">\n";
  svg.line(b0, b1, "class=\"scale-bar\"");
  for (const Eigen::Vector2d& end : {b0, b1})
    svg.line(end - Eigen::Vector2d(0, 5), end + Eigen::Vector2d(0, 5));
  svg << "</g>\n";
  svg.text(b1 + Eigen::Vector2d(8, 5), formatLength(frame.scaleBar()),
           "class=\"scale-label\" font-family=\"sans-serif\" font-size=\"14\" fill=\"#202124\"");

  // Title block under the drawing, with the axes drawn at its right.
  const double top = frame.height();
  svg << "<g id=\"title-block\" font-family=\"sans-serif\" fill=\"#202124\">\n"
      << "<rect x=\"4\" y=\"" << top + 4 << "\" width=\"" << width - 8 << "\" height=\""
      << block_height - 8 << "\" fill=\"none\" stroke=\"#202124\"/>\n";
  svg.text({12, top + 24}, title, "class=\"title\" font-size=\"16\" font-weight=\"bold\"");
  for (std::size_t i = 0; i < block.size(); ++i)
    svg.text({12, top + 24 + kLineHeight * double(i + 1)}, block[i], "font-size=\"12\"");
  const Eigen::Vector2d o(width - 50, top + block_height - 18);
  svg << "<g id=\"axes\" stroke=\"#202124\" stroke-width=\"1.5\">\n";
  svg.line(o, o + Eigen::Vector2d(30, 0));
  svg.line(o, o - Eigen::Vector2d(0, 30));
  svg.line(o + Eigen::Vector2d(30, 0), o + Eigen::Vector2d(25, -3));
  svg.line(o + Eigen::Vector2d(30, 0), o + Eigen::Vector2d(25, 3));
  svg.line(o - Eigen::Vector2d(0, 30), o - Eigen::Vector2d(3, 25));
  svg.line(o - Eigen::Vector2d(0, 30), o - Eigen::Vector2d(-3, 25));
  svg << "</g>\n";
  svg.text(o + Eigen::Vector2d(34, 4), "x", "font-size=\"12\"");
  svg.text(o + Eigen::Vector2d(-4, -34), "y", "font-size=\"12\"");
  svg << "</g>\n</svg>\n";
  return svg.str();
}

Status writeFloorPlanSvg(const FloorPlan& plan, const std::string& path,
                         const SvgOptions& options) {
  return writeTextFile(path, floorPlanToSvg(plan, options));
}

}  // namespace cicerone::modeling
