// ModelView: the ground-truth layer shows walls where they are and can be hidden.
#include <vtkRenderer.h>

#include <QDir>
#include <QElapsedTimer>
#include <QTest>
#include <cmath>

#include "core/geometry/pose2.h"
#include "core/sim/world.h"
#include "tests/widgets/widget_test_registry.h"
#include "widgets/model_view.h"
#include "widgets/vtk_widget.h"

using cicerone::geometry::Pose2;
using cicerone::sim::Obstacle;
using cicerone::sim::Painting;
using cicerone::sim::Wall;
using cicerone::sim::World;
using cicerone::widgets::ModelView;

namespace {

// A 6 m x 4 m room, open to the south (the camera side), with a painting and two obstacles.
World smallRoom() {
  World world;
  world.name = "test room";
  Wall north;
  north.id = "north";
  north.polyline = {{-3.0, -2.0}, {-3.0, 2.0}, {3.0, 2.0}, {3.0, -2.0}};
  north.height = 2.5;
  north.texture = "plaster";
  world.walls.push_back(north);
  Wall south;
  south.id = "south_stub";
  south.polyline = {{-3.0, -2.0}, {-2.0, -2.0}};
  south.height = 2.5;
  south.texture = "brick";
  world.walls.push_back(south);
  Painting painting;
  painting.wall_id = "north";
  painting.segment = 1;
  painting.offset = 2.2;
  painting.width = 1.6;
  painting.height = 1.0;
  painting.bottom = 0.9;
  painting.seed = 7;
  world.paintings.push_back(painting);
  Obstacle pillar;
  pillar.kind = Obstacle::Kind::Pillar;
  pillar.pose = Pose2(-1.5, 0.5, 0.0);
  pillar.size = {0.4, 0.4};
  pillar.height = 2.5;
  pillar.texture = "marble";
  world.obstacles.push_back(pillar);
  Obstacle pedestal;
  pedestal.kind = Obstacle::Kind::Pedestal;
  pedestal.pose = Pose2(1.5, 0.0, 0.4);
  pedestal.size = {0.6, 0.6};
  pedestal.height = 1.0;
  world.obstacles.push_back(pedestal);
  return world;
}

// Pixel of a world point in a grab of the view (Qt's y axis points down).
QPoint pixelOf(ModelView& view, double x, double y, double z) {
  vtkRenderer* r = view.vtkWidget()->renderer();
  r->SetWorldPoint(x, y, z, 1.0);
  r->WorldToDisplay();
  const double* d = r->GetDisplayPoint();
  const double dpr = view.vtkWidget()->devicePixelRatioF();
  return {int(std::lround(d[0] / dpr)), int(std::lround(view.vtkWidget()->height() - 1 - d[1] / dpr))};
}

int countDiffering(const QImage& image, QRgb background) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) n += (image.pixel(x, y) != background) ? 1 : 0;
  }
  return n;
}

QString artifactsDir() {
  const QByteArray env = qgetenv("CICERONE_ARTIFACTS_DIR");
  return env.isEmpty() ? QStringLiteral(CICERONE_ARTIFACTS_DIR) : QString::fromLocal8Bit(env);
}

}  // namespace

class ModelViewTest : public QObject {
  Q_OBJECT

 private slots:
  void groundTruthLayerShowsAndHides() {
    ModelView view;
    view.resize(640, 420);
    view.setGroundTruthWorld(smallRoom());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_VERIFY(view.framesRendered() >= 1);
    const QImage shown = view.vtkWidget()->grabFramebuffer();
    QVERIFY(QDir().mkpath(artifactsDir()));
    const QString path = artifactsDir() + QStringLiteral("/model_view.png");
    QVERIFY(shown.save(path));
    qInfo("screenshot: %s (last VTK frame %.1f ms)", qPrintable(path),
          view.vtkWidget()->lastFrameMilliseconds());

    const QRgb background = shown.pixel(2, 2);  // the sky above the far wall
    // The middle of the north wall, off the painting, is wall-coloured, not background.
    const QPoint wall = pixelOf(view, -1.0, 2.0, 1.8);
    QVERIFY(QRect(QPoint(0, 0), shown.size()).contains(wall));
    QVERIFY2(shown.pixel(wall) != background, qPrintable(QColor(shown.pixel(wall)).name()));
    const int shown_pixels = countDiffering(shown, background);
    QVERIFY2(shown_pixels > shown.width() * shown.height() / 4, qPrintable(QString::number(shown_pixels)));

    const int frames = view.framesRendered();
    view.setGroundTruthVisible(false);
    QVERIFY(!view.isGroundTruthVisible());
    QTRY_VERIFY(view.framesRendered() > frames);
    const QImage hidden = view.vtkWidget()->grabFramebuffer();
    QCOMPARE(hidden.pixel(wall), background);
    QCOMPARE(countDiffering(hidden, background), 0);

    view.setGroundTruthVisible(true);
    const QImage again = view.vtkWidget()->grabFramebuffer();
    QCOMPARE(again.pixel(wall), shown.pixel(wall));
  }

  void showsRobotMarker() {
    ModelView view;
    view.resize(400, 300);
    view.setGroundTruthWorld(smallRoom());
    view.setGroundTruthVisible(false);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_VERIFY(view.framesRendered() >= 1);
    const QImage empty = view.vtkWidget()->grabFramebuffer();
    const QRgb background = empty.pixel(2, 2);
    QCOMPARE(countDiffering(empty, background), 0);  // no marker before a pose is known

    view.setRobotPose(Pose2(0.5, -0.5, 1.0));
    const QImage with_robot = view.vtkWidget()->grabFramebuffer();
    const QPoint robot = pixelOf(view, 0.5, -0.5, 0.2);
    QVERIFY(with_robot.pixel(robot) != background);

    view.setRobotVisible(false);
    QCOMPARE(countDiffering(view.vtkWidget()->grabFramebuffer(), background), 0);
  }

  void rendersOnlyWhenNeeded() {
    ModelView view;
    view.resize(400, 300);
    view.setGroundTruthWorld(smallRoom());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_VERIFY(view.framesRendered() >= 1);
    QTest::qWait(200);
    const int frames = view.framesRendered();
    QTest::qWait(400);
    QCOMPARE(view.framesRendered(), frames);
    view.setRobotPose(Pose2(0.0, 0.0, 0.0));
    QTRY_COMPARE(view.framesRendered(), frames + 1);
    view.resetCamera();
    QTRY_COMPARE(view.framesRendered(), frames + 2);
  }

  void showsTheMuseumWorld() {
    const std::string path = CICERONE_SOURCE_DIR "/resources/worlds/museum.json";
    const auto world = cicerone::sim::loadWorld(path);
    if (!world) QSKIP("resources/worlds/museum.json does not load");
    ModelView view;
    view.resize(900, 600);
    QElapsedTimer timer;
    timer.start();
    view.setGroundTruthWorld(*world);
    const qint64 build_ms = timer.elapsed();
    view.setRobotPose(world->robot_start);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_VERIFY(view.framesRendered() >= 1);
    const double first_ms = view.vtkWidget()->lastFrameMilliseconds();
    double total_ms = 0.0;
    constexpr int kFrames = 10;
    for (int i = 0; i < kFrames; ++i) {
      view.vtkWidget()->requestRender();
      view.vtkWidget()->grabFramebuffer();
      total_ms += view.vtkWidget()->lastFrameMilliseconds();
    }
    const QImage image = view.vtkWidget()->grabFramebuffer();
    QVERIFY(image.save(artifactsDir() + QStringLiteral("/model_view_museum.png")));
    qInfo("museum (%zu walls, %zu obstacles): scene built in %lld ms, first VTK frame %.1f ms, "
          "then %.2f ms per frame at 900x600",
          world->walls.size(), world->obstacles.size(), build_ms, first_ms, total_ms / kFrames);
    QVERIFY(countDiffering(image, image.pixel(2, 2)) > image.width() * image.height() / 4);
  }

  void frameTimes() {
    ModelView view;
    view.resize(800, 600);
    view.setGroundTruthWorld(smallRoom());
    view.setRobotPose(Pose2(0.0, 0.0, 0.0));
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_VERIFY(view.framesRendered() >= 1);
    const double first_ms = view.vtkWidget()->lastFrameMilliseconds();
    constexpr int kFrames = 20;
    double total_ms = 0.0;
    for (int i = 0; i < kFrames; ++i) {
      view.setRobotPose(Pose2(0.05 * i, 0.0, 0.1 * i));
      view.vtkWidget()->grabFramebuffer();
      total_ms += view.vtkWidget()->lastFrameMilliseconds();
    }
    qInfo("800x600 room: first VTK frame %.1f ms, then %.2f ms per frame", first_ms,
          total_ms / kFrames);
  }
};

CICERONE_REGISTER_TEST(ModelViewTest);

#include "model_view_test.moc"
