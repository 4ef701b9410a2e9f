#include "app/cli/plan_image.h"

#include <QImage>
#include <QPainter>
#include <algorithm>

#include "core/modeling/plan_frame.h"

namespace cicerone::cli {

bool writeFloorPlanPng(const modeling::FloorPlan& plan, const QString& path, const QString& title,
                       double pixels_per_metre) {
  const modeling::PlanFrame frame = modeling::planFrame(plan, pixels_per_metre);
  QImage image(int(frame.width()), int(frame.height()), QImage::Format_RGB32);
  if (image.isNull()) return false;
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  auto at = [&](const Eigen::Vector2d& v) {
    const Eigen::Vector2d px = frame.toPixel(v);
    return QPointF(px.x(), px.y());
  };
  const double k = frame.pixels_per_metre;

  p.setPen(QPen(QColor(0x9a, 0xa0, 0xa6), 1.5, Qt::DashLine));
  for (const auto& o : plan.openings) p.drawLine(at(o.a), at(o.b));
  p.setPen(QPen(QColor(0x20, 0x21, 0x24), std::max(2.0, 0.1 * k), Qt::SolidLine, Qt::SquareCap));
  for (const auto& w : plan.walls) p.drawLine(at(w.a), at(w.b));
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(0xd9, 0x30, 0x25));
  const double r = std::max(2.0, 0.06 * k);
  for (const auto& c : plan.corners) p.drawEllipse(at(c.position), r, r);

  const double bar = frame.scaleBar();
  const Eigen::Vector2d b0 = frame.scaleBarStart(), b1 = b0 + Eigen::Vector2d(bar, 0);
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
