#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/pipeline/rate_meter.h"
#include "core/sensors/camera_frame.h"

namespace cicerone::widgets {

/// The latest camera image, scaled to fit, with its rate and timestamp.
class CameraView : public QWidget {
  Q_OBJECT
 public:
  explicit CameraView(QWidget* parent = nullptr);

  void setFrame(std::shared_ptr<const sensors::CameraFrame> frame);
  int framesDrawn() const { return frames_drawn_; }
  int framesReceived() const { return frames_received_; }
  double frameRateHz() const { return rate_.rateHz(); }
  /// The image currently shown (shares the frame's pixels).
  const QImage& image() const { return image_; }

  /// Times are shown from the first message of the session on (logs carry Unix times).
  void resetTimeOrigin() { time_origin_.reset(); }

  QSize sizeHint() const override { return {400, 300}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::optional<double> time_origin_;
  std::shared_ptr<const sensors::CameraFrame> frame_;
  QImage image_;
  int frames_drawn_ = 0;
  int frames_received_ = 0;
  pipeline::RateMeter rate_{3.0};
};

}  // namespace cicerone::widgets
