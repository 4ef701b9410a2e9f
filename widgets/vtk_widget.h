#pragma once

#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <memory>

// Forward declarations only: moc on headers that include VTK is very slow.
class vtkRenderWindow;
class vtkRenderer;
class vtkRenderWindowInteractor;

namespace cicerone::widgets {

/// A QOpenGLWidget hosting a VTK scene (VTK's own Qt widget is built for Qt5 on Debian).
///
/// VTK renders into its own framebuffer inside paintGL; the result is blitted into the widget's
/// framebuffer. Mouse, wheel and key events go to a VTK interactor. Rendering happens only on
/// demand: on requestRender(), on interaction, on resize, and when the widget is exposed anew.
/// The GL context may be destroyed and recreated (re-parenting into another top-level window);
/// VTK's graphics resources are released and rebuilt then.
class VtkWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkWidget(QWidget* parent = nullptr);
  ~VtkWidget() override;

  vtkRenderWindow* renderWindow() const;
  vtkRenderer* renderer() const;
  vtkRenderWindowInteractor* interactor() const;

  /// Marks the scene changed: VTK renders again on the next paint (scheduled here).
  void requestRender();

  /// Number of VTK frames rendered so far (for tests and diagnostics).
  int framesRendered() const;
  /// Duration of the last VTK render, in milliseconds (render only, without the blit).
  double lastFrameMilliseconds() const;
  /// How often a GL context was initialised for this widget (re-parenting creates a new one).
  int contextInitializations() const;

  /// The surface format VTK needs: OpenGL 3.2 core, no multisampling in the context.
  static QSurfaceFormat defaultFormat();
  /// Sets defaultFormat() as Qt's default. Call before the QApplication is constructed.
  static void setDefaultSurfaceFormat();

 signals:
  /// Emitted after each VTK frame.
  void frameRendered();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  bool event(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;

 private:
  void cleanupContext();
  void forwardKey(QKeyEvent* event, bool press);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cicerone::widgets
