// PeopleOverlay and LidarView: people drawn where the tracker says they are, the target
// highlighted, and a click on a person picks her.
#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <limits>

#include "tests/widgets/widget_test_registry.h"
#include "widgets/lidar_view.h"
#include "widgets/people_overlay.h"

using namespace cicerone;

namespace {

// A laser 0.2 m ahead of the base centre; one person 2 m straight ahead of the laser, another
// 1 m ahead and 1 m to the left; one leg candidate of clutter.
std::shared_ptr<people::PeopleFrame> twoPeople() {
  auto frame = std::make_shared<people::PeopleFrame>();
  frame->timestamp = 12.0;
  people::TrackedPerson a;
  a.legs_laser = {Eigen::Vector2d(2.0, 0.1), Eigen::Vector2d(2.0, -0.1)};
  a.leg_count = 2;
  a.id = 3;
  a.position_laser = {2.0, 0.0};
  a.seen = true;
  a.covariance = Eigen::Matrix2d::Identity() * 0.01;
  a.velocity = {0.5, 0.0};
  people::TrackedPerson b;
  b.legs_laser = {Eigen::Vector2d(1.0, 1.1), Eigen::Vector2d(1.0, 0.9)};
  b.leg_count = 2;
  b.id = 7;
  b.position_laser = {1.0, 1.0};
  b.seen = true;
  b.covariance = Eigen::Matrix2d::Identity() * 0.01;
  frame->people = {a, b};
  people::LegCandidate clutter;
  clutter.position = {3.0, -1.5};
  clutter.width = 0.12;
  frame->candidates = {clutter};
  return frame;
}

const geometry::Pose2 kLaserOnBase(0.2, 0.0, 0.0);

std::shared_ptr<sensors::LaserScan> emptyScan() {
  auto scan = std::make_shared<sensors::LaserScan>();
  scan->timestamp = 12.0;
  scan->angle_min = float(-M_PI / 2);
  scan->angle_increment = float(M_PI / 180);
  scan->range_max = 8.0f;
  scan->ranges.assign(181, 8.0f);
  scan->T_base_laser = kLaserOnBase;
  return scan;
}

bool isYellowish(QColor c) { return c.red() > 200 && c.green() > 170 && c.blue() < 90; }

}  // namespace

class PeopleOverlayTest : public QObject {
  Q_OBJECT

 private slots:
  void findsThePersonUnderAPoint() {
    widgets::PeopleOverlay overlay;
    overlay.setFrame(twoPeople(), kLaserOnBase);
    // Base frame: the first person is at (2.2, 0), the second at (1.2, 1.0).
    QCOMPARE(overlay.personAt(2.2, 0.0, 0.5), 3);
    QCOMPARE(overlay.personAt(2.5, 0.2, 0.5), 3);
    QCOMPARE(overlay.personAt(1.2, 1.1, 0.5), 7);
    QCOMPARE(overlay.personAt(2.0, 0.0, 0.1), 0);  // the laser-frame spot is 0.2 m off
    QCOMPARE(overlay.personAt(3.0, -1.5, 0.5), 0);  // clutter is not a person
  }

  void drawsPeopleAndHighlightsTheTarget() {
    widgets::PeopleOverlay overlay;
    overlay.setFrame(twoPeople(), kLaserOnBase);
    people::FollowStatus status;
    status.state = people::FollowState::Following;
    status.target_id = 3;
    overlay.setFollowStatus(status);
    QImage image(400, 400, QImage::Format_RGB32);
    image.fill(Qt::black);
    const double ppm = 50.0;
    // Base origin at (200, 350), forward is up, left is left.
    auto to_widget = [&](double x, double y) { return QPointF(200.0 - y * ppm, 350.0 - x * ppm); };
    {
      QPainter painter(&image);
      overlay.draw(painter, to_widget, ppm);
    }
    QCOMPARE(overlay.peopleDrawn(), 2);
    QCOMPARE(overlay.candidatesDrawn(), 1);
    // The target's footprint ring (0.28 m) passes through these pixels, drawn in yellow.
    const QPointF centre = to_widget(2.2, 0.0);
    int yellow = 0;
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy)
        if (isYellowish(image.pixelColor(int(centre.x() - 0.28 * ppm) + dx, int(centre.y()) + dy))) ++yellow;
    QVERIFY2(yellow > 0, "no yellow ring left of the target");
    // The other person is not yellow.
    const QPointF other = to_widget(1.2, 1.0);
    for (int dx = -2; dx <= 2; ++dx)
      QVERIFY(!isYellowish(image.pixelColor(int(other.x() - 0.28 * ppm) + dx, int(other.y()))));
    // The target walks forward at 0.5 m/s: its arrow runs up towards (2.7, 0) in base frame.
    const QPointF arrow = to_widget(2.55, 0.0);
    int arrow_pixels = 0;
    for (int dx = -2; dx <= 2; ++dx)
      if (isYellowish(image.pixelColor(int(arrow.x()) + dx, int(arrow.y())))) ++arrow_pixels;
    QVERIFY(arrow_pixels > 0);
  }

  // Two transducers hear something (one ahead, one straight behind at 0.6 m); one hears
  // nothing: two arcs, the rear one drawn in the sonar's colour behind the robot.
  void drawsTheSonarEchoesAsArcs() {
    widgets::LidarView view;
    view.resize(400, 400);
    view.setScan(emptyScan());
    auto ring = std::make_shared<sensors::SonarRing>();
    ring->timestamp = 12.0;
    ring->T_base_sonar = {geometry::Pose2(0.15, 0.0, 0.0), geometry::Pose2(-0.25, 0.0, M_PI),
                          geometry::Pose2(0.0, 0.15, M_PI / 2)};
    ring->ranges = {1.0f, 0.6f, std::numeric_limits<float>::infinity()};
    view.setSonar(ring);
    const QImage image = view.grab().toImage();
    QCOMPARE(view.sonarArcsDrawnLastFrame(), 2);
    const QPoint behind = view.toWidget(-0.85, 0.0).toPoint();
    int cyan = 0;
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy) {
        const QColor c = image.pixelColor(behind.x() + dx, behind.y() + dy);
        cyan += c.blue() > 180 && c.green() > 150 && c.red() < 140;
      }
    QVERIFY2(cyan > 0, "no sonar arc 0.6 m behind the rear transducer");
  }

  void clickOnAPersonPicksHer() {
    widgets::LidarView view;
    view.resize(400, 400);
    view.setScan(emptyScan());
    view.setPeople(twoPeople());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QSignalSpy picked(&view, &widgets::LidarView::personClicked);
    const QPoint on_second = view.toWidget(1.2, 1.0).toPoint();
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, on_second);
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.at(0).at(0).toInt(), 7);
    // Nobody there: no pick.
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.toWidget(0.5, -1.5).toPoint());
    QCOMPARE(picked.count(), 1);
    // A drag that ends on a person pans the view; it does not pick.
    const QPoint on_first = view.toWidget(2.2, 0.0).toPoint();
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, on_first + QPoint(-40, 0));
    QTest::mouseMove(&view, on_first + QPoint(-20, 0));
    QTest::mouseMove(&view, on_first);
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, on_first);
    QCOMPARE(picked.count(), 1);
  }
};

CICERONE_REGISTER_TEST(PeopleOverlayTest);

#include "people_overlay_test.moc"
