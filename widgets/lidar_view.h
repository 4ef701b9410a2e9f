#pragma once

#include <QElapsedTimer>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/pipeline/rate_meter.h"
#include "core/sensors/laser_scan.h"
#include "core/sensors/sonar_ring.h"
#include "widgets/people_overlay.h"

namespace cicerone::widgets {

/// The current laser scan in the robot frame (forward is up), with range rings, zoom about the
/// cursor (wheel), pan (drag), and the scan and drawing rates; over it, the legs and people the
/// robot tracks and the FOLLOW target. A click on a person picks her as the target.
class LidarView : public QWidget {
  Q_OBJECT
 public:
  explicit LidarView(QWidget* parent = nullptr);

  void setScan(std::shared_ptr<const sensors::LaserScan> scan);
  /// Legs and people of the newest scan the tracker has processed (laser frame).
  void setPeople(std::shared_ptr<const people::PeopleFrame> frame);
  void setFollowStatus(const people::FollowStatus& status);
  /// The sonar ring's echoes, drawn as arcs across each transducer's beam (base frame).
  void setSonar(std::shared_ptr<const sensors::SonarRing> ring);
  int sonarArcsDrawnLastFrame() const { return sonar_arcs_last_frame_; }
  const PeopleOverlay& peopleOverlay() const { return overlay_; }
  /// Widget pixel of a point in the robot's base frame (x forward, y left).
  QPointF toWidget(double x_forward, double y_left) const;
  /// The rate the laser delivers (the view may skip scans when they come faster than it draws).
  void setSensorScanRate(double hz) { sensor_rate_hz_ = hz; }
  /// Pixels per metre.
  double scale() const { return scale_; }
  void setScale(double pixels_per_metre);
  void resetView();

  int framesDrawn() const { return frames_drawn_; }
  int scansReceived() const { return scans_received_; }
  int pointsDrawnLastFrame() const { return points_last_frame_; }
  double scanRateHz() const { return scan_rate_.rateHz(); }
  double drawRateHz() const { return draw_rate_.rateHz(); }

  /// Times are shown from the first message of the session on (logs carry Unix times).
  void resetTimeOrigin() { time_origin_.reset(); }

  QSize sizeHint() const override { return {420, 320}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 signals:
  /// A click landed on (or within 0.5 m of) the confirmed person with this identity.
  void personClicked(int id);

 private:
  std::optional<double> time_origin_;
  QPointF origin() const;
  void drawFollowBanner(QPainter& p) const;
  void drawRings(QPainter& p) const;
  void drawSonar(QPainter& p);

  std::shared_ptr<const sensors::LaserScan> scan_;
  std::shared_ptr<const sensors::SonarRing> sonar_;
  int sonar_arcs_last_frame_ = 0;
  PeopleOverlay overlay_;
  bool dragged_ = false;
  double scale_ = 40.0;
  double sensor_rate_hz_ = 0.0;
  QPointF pan_{0.0, 0.0};
  QPoint drag_start_;
  QPointF pan_at_drag_;
  int frames_drawn_ = 0;
  int scans_received_ = 0;
  int points_last_frame_ = 0;
  pipeline::RateMeter scan_rate_;  ///< over source time
  pipeline::RateMeter draw_rate_;  ///< over wall time
  QElapsedTimer clock_;
};

}  // namespace cicerone::widgets
