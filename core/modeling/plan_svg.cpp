#include "core/modeling/plan_svg.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace cicerone::modeling {
namespace {

std::string escapeXml(const std::string& s) {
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

}  // namespace

double scaleBarLength(double width) {
  double best = 1.0;
  for (double decade = 1.0; decade <= 1e4; decade *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade <= width / 5.0) best = m * decade;
  return best;
}

std::string floorPlanToSvg(const FloorPlan& plan, const SvgOptions& options) {
  Eigen::Vector2d lo(0, 0), hi(1, 1);
  if (!plan.walls.empty()) {
    lo = hi = plan.walls.front().a;
    for (const auto& w : plan.walls) {
      lo = lo.cwiseMin(w.a).cwiseMin(w.b);
      hi = hi.cwiseMax(w.a).cwiseMax(w.b);
    }
  }
  lo -= Eigen::Vector2d::Constant(options.margin);
  hi += Eigen::Vector2d::Constant(options.margin);
  hi.y() += 0.8;  // room for the scale bar below the walls
  lo.y() -= 0.8;
  const double k = options.pixels_per_metre;
  const double width = (hi.x() - lo.x()) * k, height = (hi.y() - lo.y()) * k;
  auto X = [&](double x) { return (x - lo.x()) * k; };
  auto Y = [&](double y) { return (hi.y() - y) * k; };

  std::ostringstream svg;
  svg.setf(std::ios::fixed);
  svg.precision(2);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  svg << "<g stroke=\"#9aa0a6\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\">\n";
  for (const auto& o : plan.openings)
    svg << "<line x1=\"" << X(o.a.x()) << "\" y1=\"" << Y(o.a.y()) << "\" x2=\"" << X(o.b.x())
        << "\" y2=\"" << Y(o.b.y()) << "\"/>\n";
  svg << "</g>\n<g stroke=\"#202124\" stroke-width=\"" << std::max(2.0, 0.1 * k)
      << "\" stroke-linecap=\"square\">\n";
  for (const auto& w : plan.walls)
    svg << "<line id=\"wall-" << w.id << "\" x1=\"" << X(w.a.x()) << "\" y1=\"" << Y(w.a.y())
        << "\" x2=\"" << X(w.b.x()) << "\" y2=\"" << Y(w.b.y()) << "\"/>\n";
  svg << "</g>\n<g fill=\"#d93025\">\n";
  for (const auto& c : plan.corners)
    svg << "<circle cx=\"" << X(c.position.x()) << "\" cy=\"" << Y(c.position.y()) << "\" r=\""
        << std::max(2.0, 0.06 * k) << "\"/>\n";
  svg << "</g>\n";

  // Scale bar in the bottom-left corner, with ticks at its ends.
  const double bar = scaleBarLength(hi.x() - lo.x());
  const double bx = lo.x() + 0.3, by = lo.y() + 0.4;
  svg << "<g stroke=\"#202124\" stroke-width=\"2\">\n<line x1=\"" << X(bx) << "\" y1=\"" << Y(by)
      << "\" x2=\"" << X(bx + bar) << "\" y2=\"" << Y(by) << "\"/>\n";
  for (double x : {bx, bx + bar})
    svg << "<line x1=\"" << X(x) << "\" y1=\"" << Y(by) - 5 << "\" x2=\"" << X(x) << "\" y2=\""
        << Y(by) + 5 << "\"/>\n";
  svg << "</g>\n<text x=\"" << X(bx + bar) + 8 << "\" y=\"" << Y(by) + 5
      << "\" font-family=\"sans-serif\" font-size=\"14\" fill=\"#202124\">" << bar << " m</text>\n";
  if (!options.title.empty())
    svg << "<text x=\"8\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\" fill=\"#202124\">"
        << escapeXml(options.title) << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

Status writeFloorPlanSvg(const FloorPlan& plan, const std::string& path,
                         const SvgOptions& options) {
  std::ofstream out(path);
  if (!out) return Error{"cannot write " + path};
  out << floorPlanToSvg(plan, options);
  if (!out) return Error{"cannot write " + path};
  return Ok{};
}

}  // namespace cicerone::modeling
