#include "widgets/people_overlay.h"

#include <Eigen/Eigenvalues>
#include <QPainter>
#include <QPainterPath>
#include <cmath>

namespace cicerone::widgets {

namespace {

constexpr double kPersonRadius = 0.28;  // m: a person's footprint, drawn around the legs
constexpr double kArrowSeconds = 1.0;   // the velocity arrow ends where she will be in 1 s
constexpr double kSigmas = 2.0;         // uncertainty ellipse: 2σ (86 % of the mass in 2D)

QColor colourFor(int id) {
  // Distinct, stable hues per identity (golden-angle steps), never the target's yellow.
  const int hue = int(std::fmod(200.0 + id * 137.508, 360.0));
  return QColor::fromHsv(hue, 150, 255);
}

Eigen::Vector2d laserToBase(const geometry::Pose2& T_base_laser, const Eigen::Vector2d& p) {
  return T_base_laser * p;
}

void drawArrow(QPainter& painter, QPointF from, QPointF to) {
  painter.drawLine(from, to);
  const QPointF d = to - from;
  const double length = std::hypot(d.x(), d.y());
  if (length < 6.0) return;
  const QPointF u = d / length;
  const QPointF n(-u.y(), u.x());
  const double head = std::min(9.0, length * 0.4);
  painter.drawLine(to, to - u * head + n * head * 0.5);
  painter.drawLine(to, to - u * head - n * head * 0.5);
}

}  // namespace

void PeopleOverlay::setFrame(std::shared_ptr<const people::PeopleFrame> frame,
                             const geometry::Pose2& T_base_laser) {
  frame_ = std::move(frame);
  T_base_laser_ = T_base_laser;
}

int PeopleOverlay::personAt(double x_forward, double y_left, double radius) const {
  if (!frame_) return 0;
  int best = 0;
  double best_d = radius;
  for (const auto& person : frame_->people) {
    const Eigen::Vector2d p = laserToBase(T_base_laser_, person.position_laser);
    const double d = std::hypot(p.x() - x_forward, p.y() - y_left);
    if (d <= best_d) {
      best_d = d;
      best = person.id;
    }
  }
  return best;
}

void PeopleOverlay::draw(QPainter& painter, const BaseToWidget& to_widget,
                         double pixels_per_metre) const {
  candidates_drawn_ = 0;
  people_drawn_ = 0;
  if (!frame_) return;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  const auto at = [&](const Eigen::Vector2d& laser) {
    const Eigen::Vector2d b = laserToBase(T_base_laser_, laser);
    return to_widget(b.x(), b.y());
  };

  // Every leg-shaped interval: faint rings of its width.
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(160, 160, 170, 150), 1));
  for (const auto& c : frame_->candidates) {
    const double r = std::max(2.5, 0.5 * c.width * pixels_per_metre);
    painter.drawEllipse(at(c.position), r, r);
    ++candidates_drawn_;
  }
  // Legs that belong to confirmed people: filled.
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(120, 230, 140));
  for (const auto& leg : frame_->legs_laser) {
    const double r = std::max(3.0, 0.06 * pixels_per_metre);
    painter.drawEllipse(at(leg), r, r);
  }

  // The rotation from the odometry frame (covariance, velocity) to the base frame.
  const double to_base = T_base_laser_.theta() - frame_->T_odom_laser.theta();
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(to_base).toRotationMatrix();
  for (const auto& person : frame_->people) {
    const bool target = person.id == status_.target_id && status_.target_id != 0;
    const QColor colour = target ? QColor(255, 215, 0) : colourFor(person.id);
    const Eigen::Vector2d centre_base = laserToBase(T_base_laser_, person.position_laser);
    const QPointF centre = to_widget(centre_base.x(), centre_base.y());

    // 2σ ellipse of the position covariance, in the base frame.
    const Eigen::Matrix2d cov = R * person.covariance * R.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    if (eig.info() == Eigen::Success) {
      const Eigen::Vector2d axes = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt() * kSigmas;
      const Eigen::Vector2d major = eig.eigenvectors().col(1);
      // Widget y grows downwards and x is the robot's left: measure the angle on screen.
      const QPointF tip = to_widget(centre_base.x() + major.x(), centre_base.y() + major.y());
      const double screen_angle = std::atan2(tip.y() - centre.y(), tip.x() - centre.x());
      painter.save();
      painter.translate(centre);
      painter.rotate(screen_angle * 180.0 / M_PI);
      painter.setPen(QPen(colour, 1, Qt::DashLine));
      painter.setBrush(Qt::NoBrush);
      painter.drawEllipse(QPointF(0, 0), std::max(2.0, axes.y() * pixels_per_metre),
                          std::max(2.0, axes.x() * pixels_per_metre));
      painter.restore();
    }

    // Footprint, dimmer when this scan did not see her (predicted through an occlusion).
    QColor ring = colour;
    if (!person.seen) ring.setAlpha(120);
    painter.setPen(QPen(ring, target ? 3.5 : 2.0, person.seen ? Qt::SolidLine : Qt::DotLine));
    painter.setBrush(Qt::NoBrush);
    const double r = kPersonRadius * pixels_per_metre;
    painter.drawEllipse(centre, r, r);

    // Velocity over ground, rotated into the base frame.
    const Eigen::Vector2d v = R * person.velocity;
    if (v.norm() > 0.05) {
      const Eigen::Vector2d end = centre_base + v * kArrowSeconds;
      painter.setPen(QPen(colour, 2));
      drawArrow(painter, centre, to_widget(end.x(), end.y()));
    }

    QFont font = painter.font();
    font.setBold(target);
    painter.setFont(font);
    painter.setPen(colour);
    const QString label = target ? QStringLiteral("#%1 target").arg(person.id)
                                 : QStringLiteral("#%1").arg(person.id);
    painter.drawText(centre + QPointF(r + 4, -r), label);
    ++people_drawn_;
  }
  painter.restore();
}

}  // namespace cicerone::widgets
