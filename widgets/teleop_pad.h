#pragma once

#include <QWidget>

class QToolButton;

namespace cicerone::widgets {

/// An on-screen pad to drive the robot by hand: hold an arrow to move, release to stop.
/// It reports the wanted velocity as fractions of the maximum (-1..1); keys do the same
/// through setKeyState().
class TeleopPad : public QWidget {
  Q_OBJECT
 public:
  explicit TeleopPad(QWidget* parent = nullptr);

  /// Forward (-1..1) and turn (-1..1, left positive) currently wanted by pad or keys.
  double forward() const;
  double turn() const;
  /// Keyboard state from the window's key handling.
  void setKeyState(bool up, bool down, bool left, bool right);

 signals:
  void changed(double forward, double turn);

 private:
  QToolButton* makeButton(const QString& text, const QString& tip, int row, int column);
  void emitChanged();

  bool key_up_ = false, key_down_ = false, key_left_ = false, key_right_ = false;
  QToolButton* up_;
  QToolButton* down_;
  QToolButton* left_;
  QToolButton* right_;
};

}  // namespace cicerone::widgets
