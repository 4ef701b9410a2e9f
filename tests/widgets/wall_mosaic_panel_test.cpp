// WallMosaicPanel: the selected wall's face texture with its images' outlines and corner lines,
// drawn where the face's coordinates say, a left face shown mirrored back as seen from its side.
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QMouseEvent>
#include <QTest>

#include "tests/widgets/widget_test_registry.h"
#include "widgets/wall_mosaic_panel.h"
#include "widgets/wall_mosaic_view.h"

using cicerone::texturing::CornerLine;
using cicerone::texturing::FaceSide;
using cicerone::texturing::FaceTexture;
using cicerone::widgets::WallMosaicPanel;
using cicerone::widgets::WallMosaicView;

namespace {

constexpr double kCm = 0.01;  // texel size of the test faces

/// A 2 m x 1 m face at 1 cm: red on u < 1 m, blue beyond, except u > 1.5 m: seen but
/// untextured at the top half, unseen at the bottom; one image outline over u 0.2 .. 1.0 m,
/// v 0.1 .. 0.9 m, and one corner line 5 cm into the face at end a.
FaceTexture face(int wall, FaceSide side) {
  FaceTexture f;
  f.wall_id = wall;
  f.side = side;
  f.metres_per_pixel_u = f.metres_per_pixel_v = kCm;
  f.image = cicerone::sensors::RgbImage(200, 100);
  f.textured.assign(200 * 100, 1);
  f.seen.assign(200 * 100, 1);
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 200; ++j) {
      std::uint8_t* p = f.image.row(i) + 3 * j;
      p[0] = j < 100 ? 220 : 0, p[1] = 0, p[2] = j < 100 ? 0 : 220;
      if (j >= 150) {
        f.textured[size_t(i * 200 + j)] = 0;
        f.seen[size_t(i * 200 + j)] = i < 50;
      }
    }
  f.frames = {3};
  f.outlines = {{3, {{0.2, 0.1}, {1.0, 0.1}, {1.0, 0.9}, {0.2, 0.9}}}};
  f.corner_lines = {CornerLine{3, 0, 0.05, 300.0, 310.0}};
  f.corner_sightings = 2;
  f.coverage = 0.875;
  f.seen_area = 1.75;
  return f;
}

QColor pixel(const QImage& image, QPointF p) { return image.pixelColor(p.toPoint()); }

bool near(const QColor& a, const QColor& b, int tolerance = 40) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

/// Some pixel within `radius` of p has the colour.
bool colourNear(const QImage& image, QPointF p, const QColor& c, int radius = 2) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx)
      if (near(image.pixelColor(p.toPoint() + QPoint(dx, dy)), c, 60)) return true;
  return false;
}

const QColor kRed(220, 0, 0), kBlue(0, 0, 220);

void moveTo(QWidget* w, QPointF at) {
  QMouseEvent move(QEvent::MouseMove, at, w->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &move);
}

}  // namespace

class WallMosaicPanelTest : public QObject {
  Q_OBJECT

  /// The panel on screen with wall 7's faces (and wall 8's left face), showing wall 7's `side`.
  std::unique_ptr<WallMosaicPanel> shown(FaceSide side = FaceSide::Right) {
    auto panel = std::make_unique<WallMosaicPanel>();
    panel->resize(900, 560);
    panel->setTextures(std::make_shared<std::vector<FaceTexture>>(
        std::vector<FaceTexture>{face(7, FaceSide::Right), face(7, FaceSide::Left), face(8, FaceSide::Left)}));
    panel->show();
    panel->activateWindow();
    [&] { QVERIFY(QTest::qWaitForWindowExposed(panel.get())); }();
    panel->setWall(7);
    panel->setSide(side);
    QCoreApplication::processEvents();
    return panel;
  }

 private slots:
  void drawsTheTextureAndWhatIsMissing() {
    auto panel = shown();
    WallMosaicView* view = panel->view();
    const QImage image = view->grab().toImage();
    QVERIFY(near(pixel(image, view->toWidget(0.5, 0.3)), kRed));
    QVERIFY(near(pixel(image, view->toWidget(1.2, 0.3)), kBlue));
    QVERIFY(near(pixel(image, view->toWidget(1.75, 0.25)), WallMosaicView::kUntexturedColour));
    QVERIFY(near(pixel(image, view->toWidget(1.75, 0.75)), WallMosaicView::kUnseenColour));
    // Red on the left: the right face reads a -> b from left to right.
    QVERIFY(view->toWidget(0.5, 0.5).x() < view->width() / 2);
  }

  void drawsOutlinesAndCornerLinesWhereTheFaceSays() {
    auto panel = shown();
    WallMosaicView* view = panel->view();
    QImage image = view->grab().toImage();
    QVERIFY(colourNear(image, view->toWidget(0.6, 0.1), WallMosaicView::outlineColour(0)));
    QVERIFY(colourNear(image, view->toWidget(0.2, 0.5), WallMosaicView::outlineColour(0)));
    QVERIFY(colourNear(image, view->toWidget(0.05, 0.5), WallMosaicView::kCornerLineColour, 1));
    QVERIFY(!colourNear(image, view->toWidget(0.6, 0.5), WallMosaicView::outlineColour(0)));
    panel->findChild<QCheckBox*>("mosaicOutlines")->setChecked(false);
    panel->findChild<QCheckBox*>("mosaicCorners")->setChecked(false);
    image = view->grab().toImage();
    QVERIFY(!colourNear(image, view->toWidget(0.6, 0.1), WallMosaicView::outlineColour(0)));
    QVERIFY(near(pixel(image, view->toWidget(0.05, 0.5)), kRed));
  }

  void leftFaceIsShownAsSeenFromItsSide() {
    auto panel = shown(FaceSide::Left);
    WallMosaicView* view = panel->view();
    const QImage image = view->grab().toImage();
    const QPointF red = view->toWidget(0.5, 0.3);
    QVERIFY(red.x() > view->width() / 2);  // end a on the right
    QVERIFY(near(pixel(image, red), kRed));
    QVERIFY(near(pixel(image, view->toWidget(1.2, 0.3)), kBlue));
    QVERIFY(colourNear(image, view->toWidget(0.6, 0.1), WallMosaicView::outlineColour(0)));
    QVERIFY(colourNear(image, view->toWidget(0.05, 0.5), WallMosaicView::kCornerLineColour, 1));
    QCOMPARE(panel->findChild<QComboBox*>("mosaicSide")->currentData().toInt(), int(FaceSide::Left));
  }

  void summaryTellsWhatWasDone() {
    auto panel = shown();
    const QString s = panel->summary();
    QVERIFY2(s.contains("Wall 7, right face: direct, 1 image"), qPrintable(s));
    QVERIFY2(s.contains("87.5 % of the 1.8 m² seen textured"), qPrintable(s));
    QVERIFY2(s.contains("1 line(s) in 2 sighting(s), median 5.0 cm off the plan"), qPrintable(s));
    QVERIFY2(!s.contains("rather than"), qPrintable(s));
    // A face whose placement was chosen among ways tried says what each of them measured.
    std::vector<FaceTexture> chosen{face(7, FaceSide::Right)};
    chosen.front().method = "mosaic";
    cicerone::texturing::PlacementCandidate direct, mosaic;
    direct.method = "direct";
    direct.misregistration = 0.0123;
    mosaic.method = "mosaic";
    mosaic.misregistration = 0.0008;
    mosaic.departure = 0.011;
    chosen.front().candidates = {direct, mosaic};
    panel->setTextures(std::make_shared<std::vector<FaceTexture>>(chosen));
    const QString why = panel->summary();
    QVERIFY2(why.contains("right face: mosaic, 1 image(s) (images agree to 0.8 mm, 1.1 cm from their poses; "
                          "rather than direct: images agree to 12.3 mm, 0.0 cm from their poses)"),
             qPrintable(why));
    panel->setTextures(std::make_shared<std::vector<FaceTexture>>(
        std::vector<FaceTexture>{face(7, FaceSide::Right), face(7, FaceSide::Left), face(8, FaceSide::Left)}));
    // A wall with only a left face shows it, whatever face was chosen before.
    panel->setWall(8);
    QCOMPARE(panel->side(), FaceSide::Left);
    QVERIFY(panel->face() != nullptr);
    panel->setWall(99);
    QVERIFY(panel->face() == nullptr);
    QVERIFY2(panel->summary().contains("no camera image sees it"), qPrintable(panel->summary()));
    panel->setTextures(nullptr);
    QVERIFY2(panel->summary().contains("not textured yet"), qPrintable(panel->summary()));
    panel->setWall(0);
    QVERIFY2(panel->summary().contains("No wall selected"), qPrintable(panel->summary()));
  }

  void hoverNamesThePlaceAndTheImages() {
    auto panel = shown();
    WallMosaicView* view = panel->view();
    moveTo(view, view->toWidget(0.5, 0.5));
    const QString inside = panel->findChild<QLabel*>("mosaicHover")->text();
    QVERIFY2(inside.contains("0.50 m from end a") && inside.contains("images 4"), qPrintable(inside));
    moveTo(view, view->toWidget(1.2, 0.5));
    const QString outside = panel->findChild<QLabel*>("mosaicHover")->text();
    QVERIFY2(outside.contains("1.20 m from end a") && !outside.contains("images"), qPrintable(outside));
  }

  void wheelZoomsAroundTheCursor() {
    auto panel = shown();
    WallMosaicView* view = panel->view();
    const QPointF at = view->toWidget(0.8, 0.4);
    QWheelEvent wheel(at, view->mapToGlobal(at), {}, {0, 240}, Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                      false);
    QCoreApplication::sendEvent(view, &wheel);
    QVERIFY(!view->fitted());
    const QPointF still = view->toWidget(0.8, 0.4);
    QVERIFY(std::abs(still.x() - at.x()) < 1e-6 && std::abs(still.y() - at.y()) < 1e-6);
    QVERIFY(view->toWidget(1.0, 0.4).x() - still.x() > 0.2 * (view->width() - 24) / 2.0 * 1.2);
    view->fit();
    QVERIFY(view->fitted());
  }
};

CICERONE_REGISTER_TEST(WallMosaicPanelTest);

#include "wall_mosaic_panel_test.moc"
