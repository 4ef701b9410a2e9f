#include "widgets/wall_mosaic_view.h"

#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace cicerone::widgets {
namespace {

constexpr double kMargin = 12.0;  // px around the fitted face

/// The texture with what has no texture marked: seen but untextured in orange (the map's
/// "drive here again" colour), never seen in grey.
QImage displayImage(const texturing::FaceTexture& f) {
  QImage out(f.width(), f.height(), QImage::Format_RGB888);
  const QColor miss = WallMosaicView::kUntexturedColour, unseen = WallMosaicView::kUnseenColour;
  for (int i = 0; i < f.height(); ++i) {
    const std::uint8_t* src = f.image.row(i);
    uchar* dst = out.scanLine(i);
    for (int j = 0; j < f.width(); ++j) {
      const size_t t = size_t(i) * size_t(f.width()) + size_t(j);
      uchar* p = dst + 3 * j;
      if (f.textured[t]) {
        p[0] = src[3 * j], p[1] = src[3 * j + 1], p[2] = src[3 * j + 2];
      } else {
        const QColor& c = f.seen[t] ? miss : unseen;
        p[0] = uchar(c.red()), p[1] = uchar(c.green()), p[2] = uchar(c.blue());
      }
    }
  }
  return out;
}

}  // namespace

const QColor WallMosaicView::kCornerLineColour(230, 0, 200);
const QColor WallMosaicView::kPlanEndColour(0, 200, 230);
const QColor WallMosaicView::kUntexturedColour(255, 140, 0);
const QColor WallMosaicView::kUnseenColour(110, 110, 110);

QColor WallMosaicView::outlineColour(int k) {
  static const QColor palette[] = {{255, 220, 0}, {0, 230, 120}, {80, 160, 255}, {255, 90, 90}, {200, 120, 255}, {255, 255, 255}};
  return palette[size_t(k) % std::size(palette)];
}

WallMosaicView::WallMosaicView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(200, 120);
  setAutoFillBackground(true);
  QPalette p = palette();
  p.setColor(QPalette::Window, QColor(40, 40, 44));
  setPalette(p);
}

void WallMosaicView::setFace(const texturing::FaceTexture* face) {
  has_face_ = face && face->width() > 0 && face->height() > 0;
  outlines_.clear();
  corner_lines_.clear();
  texture_ = QPixmap();
  if (has_face_) {
    side_ = face->side;
    length_ = face->width() * face->metres_per_pixel_u;
    height_ = face->height() * face->metres_per_pixel_v;
    outlines_ = face->outlines;
    corner_lines_ = face->corner_lines;
    QImage image = displayImage(*face);
    // As seen from its own side: the grid reads from the right-hand side of a -> b.
    if (side_ == texturing::FaceSide::Left) image = image.mirrored(true, false);
    texture_ = QPixmap::fromImage(image);
  }
  hover_images_.clear();
  fit();
}

void WallMosaicView::setShowOutlines(bool on) {
  show_outlines_ = on;
  update();
}

void WallMosaicView::setShowCornerLines(bool on) {
  show_corner_lines_ = on;
  update();
}

double WallMosaicView::faceLength() const { return std::max(1e-6, length_); }
double WallMosaicView::faceHeight() const { return std::max(1e-6, height_); }

void WallMosaicView::fit() {
  fitted_ = true;
  layoutFitted();
  update();
}

void WallMosaicView::layoutFitted() {
  const double w = std::max(1.0, width() - 2 * kMargin), h = std::max(1.0, height() - 2 * kMargin);
  scale_ = std::min(w / faceLength(), h / faceHeight());
  origin_ = QPointF((width() - faceLength() * scale_) / 2, (height() - faceHeight() * scale_) / 2);
}

QPointF WallMosaicView::toWidget(double u, double v) const {
  const double x = side_ == texturing::FaceSide::Left ? faceLength() - u : u;
  return origin_ + QPointF(x, v) * scale_;
}

texturing::FacePoint WallMosaicView::toFace(QPointF p) const {
  const QPointF q = (p - origin_) / scale_;
  return {side_ == texturing::FaceSide::Left ? faceLength() - q.x() : q.x(), q.y()};
}

std::vector<int> WallMosaicView::imagesAt(const texturing::FacePoint& p) const {
  std::vector<int> out;
  for (const auto& o : outlines_) {
    if (o.polygon.size() < 3) continue;
    // Convex polygon: inside when on the same side of every edge.
    int sign = 0;
    bool inside = true;
    for (size_t k = 0; k < o.polygon.size() && inside; ++k) {
      const auto& a = o.polygon[k];
      const auto& b = o.polygon[(k + 1) % o.polygon.size()];
      const double c = (b.u - a.u) * (p.v - a.v) - (b.v - a.v) * (p.u - a.u);
      if (std::abs(c) < 1e-12) continue;
      const int s = c > 0 ? 1 : -1;
      if (sign == 0) sign = s;
      inside = s == sign;
    }
    if (inside) out.push_back(o.frame);
  }
  return out;
}

void WallMosaicView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  if (!has_face_) {
    painter.setPen(QColor(200, 200, 200));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("No texture for this wall yet"));
    return;
  }
  if (fitted_) layoutFitted();
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  const QRectF face_rect(toWidget(side_ == texturing::FaceSide::Left ? faceLength() : 0.0, 0.0),
                         QSizeF(faceLength() * scale_, faceHeight() * scale_));
  painter.drawPixmap(face_rect, texture_, QRectF(texture_.rect()));
  painter.setRenderHint(QPainter::Antialiasing);
  if (show_outlines_) {
    for (size_t k = 0; k < outlines_.size(); ++k) {
      const auto& o = outlines_[k];
      QPolygonF poly;
      for (const auto& p : o.polygon) poly << toWidget(p.u, p.v);
      const bool hot = std::find(hover_images_.begin(), hover_images_.end(), o.frame) != hover_images_.end();
      painter.setPen(QPen(outlineColour(int(k)), hot ? 3.5 : 2.0));
      painter.setBrush(Qt::NoBrush);
      painter.drawPolygon(poly);
    }
  }
  if (show_corner_lines_) {
    painter.setPen(QPen(kPlanEndColour, 2.0, Qt::DashLine));
    for (const double u : {0.0, faceLength()}) painter.drawLine(toWidget(u, 0.0), toWidget(u, faceHeight()));
    painter.setPen(QPen(kCornerLineColour, 2.0));
    for (const auto& c : corner_lines_) painter.drawLine(toWidget(c.u, 0.0), toWidget(c.u, faceHeight()));
  }
  // Which end is which: a and b under the face's bottom corners.
  painter.setPen(QColor(220, 220, 220));
  const QPointF a = toWidget(0.0, faceHeight()), b = toWidget(faceLength(), faceHeight());
  painter.drawText(QRectF(a.x() - 20, a.y() + 1, 40, kMargin), Qt::AlignCenter, QStringLiteral("a"));
  painter.drawText(QRectF(b.x() - 20, b.y() + 1, 40, kMargin), Qt::AlignCenter, QStringLiteral("b"));
}

void WallMosaicView::resizeEvent(QResizeEvent*) {
  if (fitted_) layoutFitted();
}

void WallMosaicView::wheelEvent(QWheelEvent* e) {
  if (!has_face_) return;
  const double factor = std::pow(1.0015, e->angleDelta().y());
  const QPointF at = e->position();
  origin_ = at + (origin_ - at) * factor;
  scale_ *= factor;
  fitted_ = false;
  update();
}

void WallMosaicView::mousePressEvent(QMouseEvent* e) { drag_from_ = e->position().toPoint(); }

void WallMosaicView::mouseMoveEvent(QMouseEvent* e) {
  if (e->buttons() & Qt::LeftButton) {
    origin_ += e->position() - QPointF(drag_from_);
    drag_from_ = e->position().toPoint();
    fitted_ = false;
    update();
  }
  if (!has_face_) return;
  const texturing::FacePoint p = toFace(e->position());
  const bool inside = p.u >= 0.0 && p.u <= faceLength() && p.v >= 0.0 && p.v <= faceHeight();
  std::vector<int> images = inside ? imagesAt(p) : std::vector<int>{};
  if (images != hover_images_) {
    hover_images_ = images;
    update();
  }
  emit hovered(inside, p, images);
}

void WallMosaicView::mouseDoubleClickEvent(QMouseEvent*) { fit(); }

void WallMosaicView::leaveEvent(QEvent*) {
  if (!hover_images_.empty()) update();
  hover_images_.clear();
  emit hovered(false, {}, {});
}

}  // namespace cicerone::widgets
