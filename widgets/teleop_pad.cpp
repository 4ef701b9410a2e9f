#include "widgets/teleop_pad.h"

#include <QGridLayout>
#include <QLabel>
#include <QToolButton>

namespace cicerone::widgets {

TeleopPad::TeleopPad(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  grid->setSpacing(4);
  up_ = makeButton(QStringLiteral("▲"), tr("Forward (W or ↑)"), 0, 1);
  left_ = makeButton(QStringLiteral("◀"), tr("Turn left (A or ←)"), 1, 0);
  right_ = makeButton(QStringLiteral("▶"), tr("Turn right (D or →)"), 1, 2);
  down_ = makeButton(QStringLiteral("▼"), tr("Slow back (S or ↓)"), 2, 1);
  auto* hint = new QLabel(tr("Hold to drive"), this);
  hint->setAlignment(Qt::AlignCenter);
  grid->addWidget(hint, 1, 1);
  grid->setRowStretch(3, 1);
}

QToolButton* TeleopPad::makeButton(const QString& text, const QString& tip, int row, int column) {
  auto* b = new QToolButton(this);
  b->setText(text);
  b->setToolTip(tip);
  b->setMinimumSize(44, 44);
  b->setFocusPolicy(Qt::NoFocus);
  connect(b, &QToolButton::pressed, this, &TeleopPad::emitChanged);
  connect(b, &QToolButton::released, this, &TeleopPad::emitChanged);
  static_cast<QGridLayout*>(layout())->addWidget(b, row, column);
  return b;
}

double TeleopPad::forward() const {
  return double((up_->isDown() || key_up_) ? 1 : 0) - double((down_->isDown() || key_down_) ? 1 : 0);
}

double TeleopPad::turn() const {
  return double((left_->isDown() || key_left_) ? 1 : 0) -
         double((right_->isDown() || key_right_) ? 1 : 0);
}

void TeleopPad::setKeyState(bool up, bool down, bool left, bool right) {
  key_up_ = up;
  key_down_ = down;
  key_left_ = left;
  key_right_ = right;
  emitChanged();
}

void TeleopPad::emitChanged() { emit changed(forward(), turn()); }

}  // namespace cicerone::widgets
