#pragma once

#include <QImage>
#include <QOpenGLWindow>
#include <QSurfaceFormat>
#include <memory>

// Forward declarations only: moc on headers that include VTK is very slow.
class vtkRenderWindow;
class vtkRenderer;
class vtkRenderWindowInteractor;

namespace cicerone::widgets {

/// The Qt6 ↔ VTK bridge: a QOpenGLWindow hosting a vtkGenericOpenGLRenderWindow (VTK's own Qt
/// widget is built for Qt5 on Debian). VtkWidget puts it into a widget layout.
///
/// Why a window and not a QOpenGLWidget (the technique of VTK's QVTKOpenGLNativeWidget): a
/// top-level window that holds a QOpenGLWidget is composed with OpenGL every time any widget in
/// it repaints; on the software renderer that composition kept the GUI thread busy 50 ms at a
/// time and two llvmpipe threads busy all along (docs/performance.md). A native child window is
/// composed by X and the rest of the window stays raster-only.
///
/// VTK renders into its own framebuffer inside paintGL; the result is blitted into the window.
/// Mouse, wheel and key events go to a VTK interactor. Rendering happens only on demand: on
/// requestRender(), on interaction, on resize; an expose only blits the last frame again. The GL
/// context belongs to the window and survives re-parenting (docking, floating).
class VtkWindow : public QOpenGLWindow {
  Q_OBJECT

 public:
  VtkWindow();
  ~VtkWindow() override;

  vtkRenderWindow* renderWindow() const;
  vtkRenderer* renderer() const;
  vtkRenderWindowInteractor* interactor() const;

  /// Marks the scene changed: VTK renders again on the next paint (scheduled here).
  void requestRender();

  /// The picture as shown, rendered first if the scene changed; null before the first expose.
  QImage grabFrame();

  /// Number of VTK frames rendered so far (for tests and diagnostics).
  int framesRendered() const;
  /// Duration of the last VTK render, in milliseconds (render only, without the blit).
  double lastFrameMilliseconds() const;
  /// How often a GL context was initialised for this window (once, unless Qt lost it).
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
  void renderIfNeeded();
  /// Copies VTK's last frame into `framebuffer` (pixel size w × h), alpha forced to 1.
  void blitInto(unsigned framebuffer, int w, int h);
  void forwardKey(QKeyEvent* event, bool press);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cicerone::widgets
