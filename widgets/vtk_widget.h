#pragma once

#include <QImage>
#include <QWidget>

class vtkRenderWindow;
class vtkRenderer;
class vtkRenderWindowInteractor;

namespace cicerone::widgets {

class VtkWindow;

/// A widget that shows a VtkWindow (a VTK scene) inside layouts and docks, through
/// QWidget::createWindowContainer. grab() of the widget, or of any window holding it, shows the
/// 3D picture too (a native child window is otherwise missing from widget grabs).
class VtkWidget : public QWidget {
  Q_OBJECT

 public:
  explicit VtkWidget(QWidget* parent = nullptr);
  ~VtkWidget() override;

  VtkWindow* vtkWindow() const { return window_; }
  vtkRenderWindow* renderWindow() const;
  vtkRenderer* renderer() const;
  vtkRenderWindowInteractor* interactor() const;

  /// Marks the scene changed: VTK renders again soon (coalesced with other requests).
  void requestRender();
  /// The 3D picture as shown, rendered first if the scene changed.
  QImage grabFramebuffer();

  int framesRendered() const;
  double lastFrameMilliseconds() const;
  int contextInitializations() const;

  /// Sets the OpenGL format VTK needs as Qt's default. Call before the QApplication exists.
  static void setDefaultSurfaceFormat();

 signals:
  void frameRendered();

 protected:
  /// Only reached by grabs and by the region under the native window: draws the 3D picture.
  void paintEvent(QPaintEvent* event) override;

 private:
  VtkWindow* window_;  // owned by the container
  QWidget* container_;
};

}  // namespace cicerone::widgets
