// Camera textures on the plan's wall faces in the 3D view: each face shows its own image, the
// right way round, from its own side only.
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QTest>
#include <array>
#include <cmath>

#include "core/modeling/floor_plan.h"
#include "core/sensors/camera_frame.h"
#include "tests/widgets/widget_test_registry.h"
#include "widgets/model_view.h"
#include "widgets/textured_walls_layer.h"
#include "widgets/vtk_widget.h"

using namespace cicerone;

namespace {

/// Left half (towards end a) one colour, right half another: shows which way u runs.
std::shared_ptr<sensors::RgbImage> twoHalves(std::array<std::uint8_t, 3> a_side, std::array<std::uint8_t, 3> b_side) {
  auto image = std::make_shared<sensors::RgbImage>(400, 250);
  for (int y = 0; y < image->height; ++y)
    for (int x = 0; x < image->width; ++x) {
      const auto& c = x < image->width / 2 ? a_side : b_side;
      std::copy(c.begin(), c.end(), image->row(y) + 3 * x);
    }
  return image;
}

QPoint pixelOf(widgets::ModelView& view, double x, double y, double z) {
  vtkRenderer* r = view.vtkWidget()->renderer();
  r->SetWorldPoint(x, y, z, 1.0);
  r->WorldToDisplay();
  const double* d = r->GetDisplayPoint();
  const double dpr = view.vtkWidget()->devicePixelRatioF();
  return {int(std::lround(d[0] / dpr)), int(std::lround(view.vtkWidget()->height() - 1 - d[1] / dpr))};
}

void lookFrom(widgets::ModelView& view, double y) {
  vtkCamera* camera = view.vtkWidget()->renderer()->GetActiveCamera();
  camera->ParallelProjectionOff();
  camera->SetPosition(2.0, y, 1.25);
  camera->SetFocalPoint(2.0, 0.0, 1.25);
  camera->SetViewUp(0.0, 0.0, 1.0);
  view.vtkWidget()->renderer()->ResetCameraClippingRange();
  view.vtkWidget()->requestRender();
}

bool near(QRgb pixel, int r, int g, int b) {
  return std::abs(qRed(pixel) - r) < 40 && std::abs(qGreen(pixel) - g) < 40 && std::abs(qBlue(pixel) - b) < 40;
}

}  // namespace

class TexturedWallsTest : public QObject {
  Q_OBJECT

 private slots:
  void eachFaceShowsItsImageFromItsSideOnly() {
    modeling::FloorPlan plan;
    modeling::Wall wall;
    wall.id = 7;
    wall.a = {0.0, 0.0};
    wall.b = {4.0, 0.0};
    wall.height = 2.5;
    plan.walls.push_back(wall);
    widgets::ModelView view;
    view.resize(640, 420);
    view.setFloorPlan(plan);
    view.setPlanWireframe(false);
    // Right face (towards -y): red near a, blue near b. Left face (+y): green, then yellow.
    view.setWallTextures({{7, false, twoHalves({220, 30, 30}, {30, 30, 220})},
                          {7, true, twoHalves({30, 200, 30}, {220, 220, 30})},
                          {99, true, twoHalves({0, 0, 0}, {0, 0, 0})}});  // no such wall
    QCOMPARE(view.texturedFaces(), std::size_t(2));
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));

    // From the right-hand side of a -> b the image reads unmirrored: a on the left.
    lookFrom(view, -6.0);
    const QImage right = view.vtkWidget()->grabFramebuffer();
    const QRgb near_a = right.pixel(pixelOf(view, 1.0, 0.0, 1.25)), near_b = right.pixel(pixelOf(view, 3.0, 0.0, 1.25));
    QVERIFY2(near(near_a, 220, 30, 30), qPrintable(QColor(near_a).name()));
    QVERIFY2(near(near_b, 30, 30, 220), qPrintable(QColor(near_b).name()));
    QVERIFY(pixelOf(view, 1.0, 0.0, 1.25).x() < pixelOf(view, 3.0, 0.0, 1.25).x());

    // From the other side: the left face (its image is stored as seen from the right, so a's
    // half is still the one at a), never the right face's colours.
    lookFrom(view, 6.0);
    const QImage left = view.vtkWidget()->grabFramebuffer();
    const QRgb left_a = left.pixel(pixelOf(view, 1.0, 0.0, 1.25)), left_b = left.pixel(pixelOf(view, 3.0, 0.0, 1.25));
    QVERIFY2(near(left_a, 30, 200, 30), qPrintable(QColor(left_a).name()));
    QVERIFY2(near(left_b, 220, 220, 30), qPrintable(QColor(left_b).name()));

    // Hidden: the plain wall again.
    view.setWallTexturesVisible(false);
    view.vtkWidget()->requestRender();
    const QImage plain = view.vtkWidget()->grabFramebuffer();
    QVERIFY(!near(plain.pixel(pixelOf(view, 1.0, 0.0, 1.25)), 30, 200, 30));

    // The wall moves: its textures go with it; the wall deleted: they go.
    view.setWallTexturesVisible(true);
    plan.walls[0].a.y() = plan.walls[0].b.y() = 1.0;
    view.setFloorPlan(plan);
    QCOMPARE(view.texturedFaces(), std::size_t(2));
    plan.walls.clear();
    view.setFloorPlan(plan);
    QCOMPARE(view.texturedFaces(), std::size_t(0));
  }
};

CICERONE_REGISTER_TEST(TexturedWallsTest);

#include "textured_walls_test.moc"
