#include "widgets/lidar_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <vector>

namespace cicerone::widgets {

LidarView::LidarView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumSize(160, 120);
  setToolTip(tr("Laser scan in the robot frame. Wheel: zoom, drag: pan, double-click: reset, "
                "click a person: follow her."));
  clock_.start();
}

void LidarView::setScan(std::shared_ptr<const sensors::LaserScan> scan) {
  if (!scan || scan == scan_) return;
  scan_ = std::move(scan);
  ++scans_received_;
  scan_rate_.tick(scan_->timestamp);
  if (!time_origin_) time_origin_ = scan_->timestamp;
  update();
}

void LidarView::setSonar(std::shared_ptr<const sensors::SonarRing> ring) {
  if (!ring || ring == sonar_) return;
  sonar_ = std::move(ring);
  update();
}

void LidarView::drawSonar(QPainter& p) {
  sonar_arcs_last_frame_ = 0;
  if (!sonar_) return;
  // Where it heard something, the echo may come from anywhere across its beam: an arc, not a
  // point. About +-15 deg, as a Pioneer's transducers hear.
  constexpr double kHalfBeam = 0.26;
  constexpr int kSteps = 6;
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(QPen(QColor(90, 200, 230), 2, Qt::SolidLine, Qt::RoundCap));
  p.setBrush(Qt::NoBrush);
  for (size_t i = 0; i < sonar_->ranges.size() && i < sonar_->T_base_sonar.size(); ++i) {
    const float r = sonar_->ranges[i];
    if (!std::isfinite(r) || r >= sonar_->max_range) continue;
    const geometry::Pose2& T = sonar_->T_base_sonar[i];
    QPolygonF arc;
    for (int k = 0; k <= kSteps; ++k) {
      const double a = T.theta() + kHalfBeam * (2.0 * k / kSteps - 1.0);
      arc << toWidget(T.x() + r * std::cos(a), T.y() + r * std::sin(a));
    }
    p.drawPolyline(arc);
    ++sonar_arcs_last_frame_;
  }
}

void LidarView::setPeople(std::shared_ptr<const people::PeopleFrame> frame) {
  // The tracker works in the laser frame; the view draws the base frame.
  const geometry::Pose2 T_base_laser = scan_ ? scan_->T_base_laser : geometry::Pose2();
  overlay_.setFrame(std::move(frame), T_base_laser);
  update();
}

void LidarView::setFollowStatus(const people::FollowStatus& status) {
  overlay_.setFollowStatus(status);
  update();
}

void LidarView::setScale(double pixels_per_metre) {
  scale_ = std::clamp(pixels_per_metre, 2.0, 2000.0);
  update();
}

void LidarView::resetView() {
  scale_ = 40.0;
  pan_ = {};
  update();
}

QPointF LidarView::origin() const {
  // The robot sits low in the view: most of a forward-looking scan is in front of it.
  return QPointF(width() / 2.0, height() * 0.75) + pan_;
}

QPointF LidarView::toWidget(double x_forward, double y_left) const {
  const QPointF o = origin();
  return {o.x() - y_left * scale_, o.y() - x_forward * scale_};
}

void LidarView::drawRings(QPainter& p) const {
  // Ring spacing: 1, 2 or 5 times a power of ten, about 60 px apart.
  const double target = 60.0 / scale_;
  const double pow10 = std::pow(10.0, std::floor(std::log10(target)));
  double step = pow10;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (pow10 * m >= target) {
      step = pow10 * m;
      break;
    }
  const QPointF o = origin();
  const double max_r = std::hypot(width(), height()) / scale_ + std::hypot(pan_.x(), pan_.y()) / scale_;
  p.setPen(QPen(QColor(70, 80, 90), 1));
  p.setFont(QFont(font().family(), 8));
  for (double r = step; r <= max_r && r / step < 200; r += step) {
    const double rp = r * scale_;
    p.drawEllipse(o, rp, rp);
    p.drawText(QPointF(o.x() + 3, o.y() - rp - 2), QString::number(r, 'g', 3) + " m");
  }
  p.drawLine(QPointF(o.x(), 0), QPointF(o.x(), height()));
  p.drawLine(QPointF(0, o.y()), QPointF(width(), o.y()));
}

void LidarView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(18, 22, 28));
  p.setRenderHint(QPainter::Antialiasing, false);
  drawRings(p);

  // The robot: a Pioneer-sized disc with its heading.
  const QPointF o = origin();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(QPen(QColor(120, 170, 255), 2));
  p.setBrush(QColor(40, 70, 120));
  p.drawEllipse(o, 0.25 * scale_, 0.25 * scale_);
  p.drawLine(o, toWidget(0.35, 0.0));

  points_last_frame_ = 0;
  if (scan_) {
    const auto& s = *scan_;
    const auto& T = s.T_base_laser;
    const double c = std::cos(T.theta()), sn = std::sin(T.theta());
    std::vector<QPointF> pts;
    pts.reserve(s.ranges.size());
    // Field of view edges, faint.
    p.setPen(QPen(QColor(60, 90, 60), 1, Qt::DashLine));
    const double reach = 1.5 * std::max(width(), height()) / scale_;
    for (double a : {double(s.angle_min), double(s.angle(s.ranges.empty() ? 0 : s.ranges.size() - 1))}) {
      const double lx = reach * std::cos(a), ly = reach * std::sin(a);
      p.drawLine(toWidget(T.x(), T.y()),
                 toWidget(T.x() + c * lx - sn * ly, T.y() + sn * lx + c * ly));
    }
    for (size_t i = 0; i < s.ranges.size(); ++i) {
      if (!s.isValid(i)) continue;
      const Eigen::Vector2f pl = s.point(i);
      pts.push_back(toWidget(T.x() + c * pl.x() - sn * pl.y(), T.y() + sn * pl.x() + c * pl.y()));
    }
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(QPen(QColor(255, 90, 70), 3, Qt::SolidLine, Qt::RoundCap));
    p.drawPoints(pts.data(), int(pts.size()));
    points_last_frame_ = int(pts.size());
  }
  drawSonar(p);
  overlay_.draw(p, [this](double x, double y) { return toWidget(x, y); }, scale_);
  drawFollowBanner(p);

  ++frames_drawn_;
  draw_rate_.tick(double(clock_.elapsed()) / 1000.0);

  p.setPen(QColor(220, 220, 220));
  p.setFont(QFont(font().family(), 9));
  const QString info =
      scan_ ? tr("%1 beams  |  scan %2 Hz  |  view %3 fps  |  t = %4 s")
                  .arg(scan_->ranges.size())
                  .arg(sensor_rate_hz_ > 0.0 ? sensor_rate_hz_ : scanRateHz(), 0, 'f', 1)
                  .arg(drawRateHz(), 0, 'f', 0)
                  .arg(scan_->timestamp - time_origin_.value_or(0.0), 0, 'f', 3)
            : tr("waiting for laser scans");
  p.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignLeft, info);
}

void LidarView::wheelEvent(QWheelEvent* event) {
  const double factor = std::pow(1.0015, event->angleDelta().y());
  const double new_scale = std::clamp(scale_ * factor, 2.0, 2000.0);
  // Keep the point under the cursor where it is.
  const QPointF cursor = event->position();
  const QPointF o = origin();
  const QPointF rel = (cursor - o) * (new_scale / scale_);
  pan_ += (cursor - rel) - o;
  scale_ = new_scale;
  update();
  event->accept();
}

void LidarView::drawFollowBanner(QPainter& p) const {
  const auto& st = overlay_.followStatus();
  if (st.state == people::FollowState::Off) return;
  QString text;
  switch (st.state) {
    case people::FollowState::Searching:
      text = tr("FOLLOW: searching (nearest moving person within 1 m in front, or click one)");
      break;
    case people::FollowState::Following:
      text = tr("FOLLOW: following #%1 at %2 m").arg(st.target_id).arg(st.distance, 0, 'f', 2);
      if (st.backing_off) text += tr(", backing away (rear sonars clear)");
      break;
    case people::FollowState::Waiting:
      text = tr("FOLLOW: #%1 lost, stopped and waiting for her").arg(st.target_id);
      break;
    case people::FollowState::ObstacleStop:
      text = tr("FOLLOW: stopped, obstacle at %1 m").arg(st.clearance, 0, 'f', 2);
      break;
    case people::FollowState::EmergencyStop:
      text = tr("FOLLOW: emergency stop engaged");
      break;
    case people::FollowState::Off:
      break;
  }
  const bool moving = st.state == people::FollowState::Following;
  p.setPen(moving ? QColor(140, 230, 150) : QColor(255, 200, 60));
  p.setFont(QFont(font().family(), 9, QFont::Bold));
  p.drawText(rect().adjusted(6, 4, -6, -6), Qt::AlignBottom | Qt::AlignLeft, text);
}

void LidarView::mousePressEvent(QMouseEvent* event) {
  drag_start_ = event->pos();
  pan_at_drag_ = pan_;
  dragged_ = false;
}

void LidarView::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton)) return;
  if ((event->pos() - drag_start_).manhattanLength() > 4) dragged_ = true;
  pan_ = pan_at_drag_ + QPointF(event->pos() - drag_start_);
  update();
}

void LidarView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || dragged_) return;
  // A click, not a drag: is there a person under it?
  const QPointF o = origin();
  const double x_forward = (o.y() - event->position().y()) / scale_;
  const double y_left = (o.x() - event->position().x()) / scale_;
  if (const int id = overlay_.personAt(x_forward, y_left, 0.5)) emit personClicked(id);
}

void LidarView::mouseDoubleClickEvent(QMouseEvent*) { resetView(); }

}  // namespace cicerone::widgets
