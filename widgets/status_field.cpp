#include "widgets/status_field.h"

#include <QPainter>

namespace cicerone::widgets {

namespace {
constexpr int kWidthStep = 40;  // px: grows rarely, by enough for the next digits
constexpr int kPadding = 6;     // px on each side
}  // namespace

StatusField::StatusField(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

void StatusField::setStatusText(const QString& text) {
  if (text == text_) return;
  text_ = text;
  const int needed = fontMetrics().horizontalAdvance(text) + 2 * kPadding;
  if (needed > preferred_width_) {
    preferred_width_ = (needed + kWidthStep - 1) / kWidthStep * kWidthStep;
    updateGeometry();  // rare: only when the text outgrows every earlier one
  }
  setToolTip(text);
  update();
}

QSize StatusField::sizeHint() const {
  return {preferred_width_, fontMetrics().height() + 4};
}

QSize StatusField::minimumSizeHint() const {
  return {fontMetrics().averageCharWidth() * 8, fontMetrics().height() + 4};
}

void StatusField::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const QRect area = rect().adjusted(kPadding, 0, -kPadding, 0);
  painter.setPen(palette().color(QPalette::WindowText));
  painter.drawText(area, Qt::AlignVCenter | Qt::AlignLeft,
                   fontMetrics().elidedText(text_, Qt::ElideRight, area.width()));
}

}  // namespace cicerone::widgets
