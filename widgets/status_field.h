#pragma once

#include <QString>
#include <QWidget>

namespace cicerone::widgets {

/// A status-bar field for text that changes many times a second. Its size hints never depend
/// on the current text: the preferred width only grows (in steps) and the minimum is small, so
/// a new number never makes Qt lay out the main window again, and a long text can never force
/// the window wider (that relayout resized the docks and re-rendered the 3D view: 35 ms on the
/// GUI thread). Text that does not fit is elided; the tooltip has all of it.
class StatusField : public QWidget {
 public:
  explicit StatusField(QWidget* parent = nullptr);

  void setStatusText(const QString& text);
  QString text() const { return text_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString text_;
  int preferred_width_ = 0;
};

}  // namespace cicerone::widgets
