#pragma once

#include <QWidget>

namespace cicerone::modeling {
struct Wall;
}

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace cicerone::widgets {

/// The selected wall of the floor plan: id, length, height (editable), support and confidence,
/// and a button to delete it. Changes are requests (signals); the owner makes them edits.
class WallInspector : public QWidget {
  Q_OBJECT
 public:
  explicit WallInspector(QWidget* parent = nullptr);

  /// Shows `wall`, or "no wall selected" for null.
  void setWall(const modeling::Wall* wall);
  int wall() const { return wall_; }

 signals:
  void heightEdited(int wall, double height);
  void deleteRequested(int wall);

 private:
  int wall_ = 0;
  QLabel* title_;
  QLabel* length_;
  QLabel* support_;
  QLabel* confidence_;
  QDoubleSpinBox* height_;
  QPushButton* delete_;
};

}  // namespace cicerone::widgets
