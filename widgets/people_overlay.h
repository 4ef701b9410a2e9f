#pragma once

#include <QPointF>
#include <functional>
#include <memory>

#include "core/geometry/pose2.h"
#include "core/people/follow_state.h"
#include "core/people/people_frame.h"

class QPainter;

namespace cicerone::widgets {

/// What the robot believes about the people around it, drawn over the lidar view: every
/// leg-shaped interval (faint rings), the legs taken by confirmed people (filled), each person
/// with its identity, velocity (an arrow to where it will be in 1 s) and 2σ position
/// uncertainty, and the FOLLOW target highlighted.
class PeopleOverlay {
 public:
  /// Maps a point of the robot's base frame (x forward, y left, metres) to widget pixels.
  using BaseToWidget = std::function<QPointF(double x_forward, double y_left)>;

  void setFrame(std::shared_ptr<const people::PeopleFrame> frame, const geometry::Pose2& T_base_laser);
  void setFollowStatus(const people::FollowStatus& status) { status_ = status; }
  const people::FollowStatus& followStatus() const { return status_; }
  bool hasFrame() const { return frame_ != nullptr; }

  void draw(QPainter& painter, const BaseToWidget& to_widget, double pixels_per_metre) const;

  /// The identity of the confirmed person nearest to a base-frame point, within `radius` m;
  /// 0 if there is none.
  int personAt(double x_forward, double y_left, double radius) const;

  /// Numbers drawn in the last frame, for tests.
  int candidatesDrawn() const { return candidates_drawn_; }
  int peopleDrawn() const { return people_drawn_; }

 private:
  std::shared_ptr<const people::PeopleFrame> frame_;
  geometry::Pose2 T_base_laser_;
  people::FollowStatus status_;
  mutable int candidates_drawn_ = 0;
  mutable int people_drawn_ = 0;
};

}  // namespace cicerone::widgets
