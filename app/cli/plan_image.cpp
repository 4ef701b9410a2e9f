#include "app/cli/plan_image.h"

#include <QImage>
#include <QPainter>
#include <algorithm>

#include "core/modeling/plan_svg.h"

namespace cicerone::cli {

bool writeFloorPlanPng(const modeling::FloorPlan& plan, const QString& path, const QString& title,
                       double pixels_per_metre) {
  Eigen::Vector2d lo(0, 0), hi(1, 1);
  if (!plan.walls.empty()) {
    lo = hi = plan.walls.front().a;
    for (const auto& w : plan.walls) {
      lo = lo.cwiseMin(w.a).cwiseMin(w.b);
      hi = hi.cwiseMax(w.a).cwiseMax(w.b);
    }
  }
  // The same frame as floorPlanToSvg: 1 m margin, 0.8 m more below and above.
  lo -= Eigen::Vector2d(1.0, 1.8);
  hi += Eigen::Vector2d(1.0, 1.8);
  const double k = pixels_per_metre;
  QImage image(int((hi.x() - lo.x()) * k), int((hi.y() - lo.y()) * k), QImage::Format_RGB32);
  if (image.isNull()) return false;
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  auto at = [&](const Eigen::Vector2d& v) {
    return QPointF((v.x() - lo.x()) * k, (hi.y() - v.y()) * k);
  };

  p.setPen(QPen(QColor(0x9a, 0xa0, 0xa6), 1.5, Qt::DashLine));
  for (const auto& o : plan.openings) p.drawLine(at(o.a), at(o.b));
  p.setPen(QPen(QColor(0x20, 0x21, 0x24), std::max(2.0, 0.1 * k), Qt::SolidLine, Qt::SquareCap));
  for (const auto& w : plan.walls) p.drawLine(at(w.a), at(w.b));
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(0xd9, 0x30, 0x25));
  const double r = std::max(2.0, 0.06 * k);
  for (const auto& c : plan.corners) p.drawEllipse(at(c.position), r, r);

  const double bar = modeling::scaleBarLength(hi.x() - lo.x());
  const Eigen::Vector2d b0(lo.x() + 0.3, lo.y() + 0.4), b1 = b0 + Eigen::Vector2d(bar, 0);
  p.setPen(QPen(QColor(0x20, 0x21, 0x24), 2));
  p.drawLine(at(b0), at(b1));
  p.drawLine(at(b0) + QPointF(0, -5), at(b0) + QPointF(0, 5));
  p.drawLine(at(b1) + QPointF(0, -5), at(b1) + QPointF(0, 5));
  QFont font("sans-serif");
  font.setPixelSize(14);
  p.setFont(font);
  p.drawText(at(b1) + QPointF(8, 5), QString("%1 m").arg(bar));
  if (!title.isEmpty()) p.drawText(QPointF(8, 20), title);
  p.end();
  return image.save(path);
}

}  // namespace cicerone::cli
