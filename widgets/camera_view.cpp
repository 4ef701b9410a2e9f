#include "widgets/camera_view.h"

#include <QPainter>

namespace cicerone::widgets {

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumSize(160, 120);
}

void CameraView::setFrame(std::shared_ptr<const sensors::CameraFrame> frame) {
  if (!frame || frame == frame_ || !frame->image) return;
  const auto& img = *frame->image;
  if (img.width <= 0 || img.height <= 0 ||
      img.pixels.size() < size_t(img.width) * size_t(img.height) * 3)
    return;  // a malformed frame is not shown; the previous one stays
  frame_ = std::move(frame);
  // Wraps the frame's pixels without a copy; frame_ keeps them alive while image_ uses them.
  image_ = QImage(frame_->image->pixels.data(), img.width, img.height, img.width * 3,
                  QImage::Format_RGB888);
  ++frames_received_;
  rate_.tick(frame_->timestamp);
  if (!time_origin_) time_origin_ = frame_->timestamp;
  update();
}

void CameraView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(12, 12, 12));
  if (image_.isNull()) {
    p.setPen(QColor(200, 200, 200));
    p.drawText(rect(), Qt::AlignCenter, tr("No camera images"));
    return;
  }
  const QSize fitted = image_.size().scaled(size(), Qt::KeepAspectRatio);
  const QRect target(QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2),
                     fitted);
  p.setRenderHint(QPainter::SmoothPixmapTransform, true);
  p.drawImage(target, image_);
  ++frames_drawn_;
  const QString info = tr("%1 × %2  |  %3 Hz  |  t = %4 s")
                           .arg(image_.width())
                           .arg(image_.height())
                           .arg(frameRateHz(), 0, 'f', 1)
                           .arg(frame_->timestamp - time_origin_.value_or(0.0), 0, 'f', 3);
  const QRect band(target.left(), target.bottom() - 20, target.width(), 20);
  p.fillRect(band, QColor(0, 0, 0, 140));
  p.setPen(QColor(235, 235, 235));
  p.drawText(band.adjusted(6, 0, -6, 0), Qt::AlignVCenter | Qt::AlignLeft, info);
}

}  // namespace cicerone::widgets
