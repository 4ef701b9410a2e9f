// VtkWidget: VTK renders into a Qt6 QOpenGLWindow inside a widget, survives re-parenting,
// takes mouse input, and shows up in widget grabs.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTest>
#include <QVBoxLayout>
#include <cmath>

#include "tests/widgets/widget_test_registry.h"
#include "widgets/vtk_widget.h"
#include "widgets/vtk_window.h"

using cicerone::widgets::VtkWidget;

namespace {

// A flat red sphere in the middle of a blue background: easy to check pixel by pixel.
void buildRedSphereScene(VtkWidget& w) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
  actor->GetProperty()->LightingOff();
  w.renderer()->AddActor(actor);
  w.renderer()->SetBackground(0.0, 0.0, 1.0);
  w.renderer()->ResetCamera();
  w.requestRender();
}

bool isRed(QColor c) { return c.red() > 200 && c.green() < 60 && c.blue() < 60 && c.alpha() == 255; }
bool isBlue(QColor c) { return c.blue() > 200 && c.red() < 60 && c.green() < 60 && c.alpha() == 255; }

// Red in the middle, opaque blue in the corners.
void checkRedSphere(const QImage& image) {
  QVERIFY(!image.isNull());
  const QColor centre = image.pixelColor(image.width() / 2, image.height() / 2);
  QVERIFY2(isRed(centre), qPrintable(QStringLiteral("centre is %1").arg(centre.name(QColor::HexArgb))));
  for (const QPoint p : {QPoint(2, 2), QPoint(image.width() - 3, 2), QPoint(2, image.height() - 3),
                         QPoint(image.width() - 3, image.height() - 3)}) {
    const QColor c = image.pixelColor(p);
    QVERIFY2(isBlue(c), qPrintable(QStringLiteral("corner (%1,%2) is %3")
                                       .arg(p.x()).arg(p.y()).arg(c.name(QColor::HexArgb))));
  }
}

// QVERIFY in a helper only leaves the helper: stop the test function too.
#define CHECK_RED_SPHERE(image)               \
  do {                                        \
    checkRedSphere(image);                    \
    if (QTest::currentTestFailed()) return;   \
  } while (false)

void sendMouse(QWindow* w, QEvent::Type type, QPoint pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent event(type, QPointF(pos), w->mapToGlobal(QPointF(pos)), button, buttons,
                    Qt::NoModifier);
  QCoreApplication::sendEvent(w, &event);
}

}  // namespace

class VtkWidgetTest : public QObject {
  Q_OBJECT

 private slots:
  void rendersKnownScene() {
    VtkWidget w;
    w.resize(320, 240);
    buildRedSphereScene(w);
    QCOMPARE(w.framesRendered(), 0);  // nothing renders before a context exists
    QElapsedTimer timer;
    timer.start();
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY(w.framesRendered() >= 1);
    qInfo("first frame: %.1f ms after show (VTK render %.1f ms)", double(timer.elapsed()),
          w.lastFrameMilliseconds());
    const QSurfaceFormat f = w.vtkWindow()->context()->format();
    qInfo("context: OpenGL %d.%d %s, depth %d, stencil %d, alpha %d, samples %d", f.majorVersion(),
          f.minorVersion(), f.profile() == QSurfaceFormat::CoreProfile ? "core" : "compat",
          f.depthBufferSize(), f.stencilBufferSize(), f.alphaBufferSize(), f.samples());
    QVERIFY(f.version() >= qMakePair(3, 2));
    QCOMPARE(f.profile(), QSurfaceFormat::CoreProfile);
    CHECK_RED_SPHERE(w.grabFramebuffer());
    // grab() goes through Qt's widget painting (the native window is not in it): same picture.
    CHECK_RED_SPHERE(w.grab().toImage());
  }

  void rendersOnlyOnDemand() {
    VtkWidget w;
    w.resize(200, 150);
    buildRedSphereScene(w);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY(w.framesRendered() >= 1);
    QTest::qWait(300);
    const int frames = w.framesRendered();
    QTest::qWait(300);
    QCOMPARE(w.framesRendered(), frames);  // idle: no busy loop
    w.requestRender();
    QTRY_COMPARE(w.framesRendered(), frames + 1);
  }

  void showsFrameRenderedOutsidePaint() {
    VtkWidget w;
    w.resize(200, 150);
    buildRedSphereScene(w);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY(w.framesRendered() >= 1);
    // Client code may call Render() directly; the widget must show that frame.
    w.renderer()->SetBackground(0.0, 1.0, 0.0);
    const int frames = w.framesRendered();
    w.renderWindow()->Render();
    QCOMPARE(w.framesRendered(), frames + 1);
    const QImage image = w.grabFramebuffer();
    QCOMPARE(w.framesRendered(), frames + 1);  // the grab blitted, it did not render again
    const QColor corner = image.pixelColor(2, 2);
    QVERIFY2(corner.green() > 200 && corner.red() < 60 && corner.blue() < 60,
             qPrintable(corner.name()));
  }

  void survivesReparenting() {
    auto* w = new VtkWidget;
    buildRedSphereScene(*w);
    QWidget first;
    (new QVBoxLayout(&first))->addWidget(w);
    first.resize(260, 200);
    first.show();
    QVERIFY(QTest::qWaitForWindowExposed(&first));
    QTRY_VERIFY(w->framesRendered() >= 1);
    CHECK_RED_SPHERE(w->grabFramebuffer());
    QCOMPARE(w->contextInitializations(), 1);

    // Into another top-level window: the GL context (and VTK's textures in it) stays.
    QWidget second;
    auto* layout = new QVBoxLayout(&second);
    second.resize(340, 260);
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    int frames = w->framesRendered();
    layout->addWidget(w);
    QTRY_VERIFY(w->isVisible());
    QTRY_VERIFY(w->vtkWindow()->isExposed());
    QTRY_VERIFY(w->framesRendered() > frames);  // new size: rendered again
    CHECK_RED_SPHERE(w->grabFramebuffer());
    CHECK_RED_SPHERE(second.grab().toImage().copy(w->geometry()));
    first.close();

    // Floating on its own (like an undocked dock widget), then back.
    frames = w->framesRendered();
    w->setParent(nullptr);
    w->resize(300, 220);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QTRY_VERIFY(w->vtkWindow()->isExposed());
    QTRY_VERIFY(w->framesRendered() > frames);
    CHECK_RED_SPHERE(w->grabFramebuffer());

    frames = w->framesRendered();
    layout->addWidget(w);
    QTRY_VERIFY(w->isVisible());
    QTRY_VERIFY(w->vtkWindow()->isExposed());
    QTRY_VERIFY(w->framesRendered() > frames);
    CHECK_RED_SPHERE(w->grabFramebuffer());
    QCOMPARE(w->contextInitializations(), 1);
    // `second` deletes the widget: its destructor finalizes VTK while the context exists.
  }

  void forwardsMouseToCamera() {
    VtkWidget w;
    w.resize(300, 200);
    buildRedSphereScene(w);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY(w.framesRendered() >= 1);
    double before[3];
    w.renderer()->GetActiveCamera()->GetPosition(before);
    const int frames = w.framesRendered();

    // Left drag rotates the trackball camera.
    QWindow* target = w.vtkWindow();
    sendMouse(target, QEvent::MouseButtonPress, {150, 100}, Qt::LeftButton, Qt::LeftButton);
    for (int x = 155; x <= 220; x += 5) {
      sendMouse(target, QEvent::MouseMove, {x, 100}, Qt::NoButton, Qt::LeftButton);
    }
    sendMouse(target, QEvent::MouseButtonRelease, {220, 100}, Qt::LeftButton, Qt::NoButton);
    double after[3];
    w.renderer()->GetActiveCamera()->GetPosition(after);
    QVERIFY(std::abs(after[0] - before[0]) + std::abs(after[1] - before[1]) +
                std::abs(after[2] - before[2]) > 0.1);
    // The interaction asked for renders; they are coalesced into scheduled paints.
    QTRY_VERIFY(w.framesRendered() > frames);
    QVERIFY(w.framesRendered() <= frames + 15);

    // The wheel zooms (dolly): the camera comes closer to the focal point.
    const double distance = w.renderer()->GetActiveCamera()->GetDistance();
    QWheelEvent wheel(QPointF(150, 100), w.mapToGlobal(QPointF(150, 100)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(target, &wheel);
    QVERIFY(w.renderer()->GetActiveCamera()->GetDistance() < distance);
  }

  void frameTimes() {
    VtkWidget w;
    w.resize(800, 600);
    buildRedSphereScene(w);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY(w.framesRendered() >= 1);
    constexpr int kFrames = 30;
    double vtk_ms = 0.0;
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < kFrames; ++i) {
      w.renderer()->GetActiveCamera()->Azimuth(3.0);
      w.requestRender();
      const QImage image = w.grabFramebuffer();  // paints: render + blit + read back
      vtk_ms += w.lastFrameMilliseconds();
    }
    w.vtkWindow()->makeCurrent();
    qInfo("800x600 sphere on %s: %.2f ms per frame including read-back, VTK render %.2f ms",
          qPrintable(QString::fromLatin1(reinterpret_cast<const char*>(
              w.vtkWindow()->context()->functions()->glGetString(GL_RENDERER)))),
          double(timer.elapsed()) / kFrames, vtk_ms / kFrames);
  }
};

CICERONE_REGISTER_TEST(VtkWidgetTest);

#include "vtk_widget_test.moc"
