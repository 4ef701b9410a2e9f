// TopologyItem: which node a click picks.
#include <QTest>
#include <memory>

#include "core/topology/hybrid_map.h"
#include "tests/widgets/widget_test_registry.h"
#include "widgets/topology_item.h"

using namespace cicerone;

class TopologyItemTest : public QObject {
  Q_OBJECT

 private slots:
  void clickPicksUserNodesFirst() {
    auto map = std::make_shared<topology::HybridMap>();
    topology::Node u;
    u.type = topology::NodeType::User;
    u.corrected_pose = geometry::Pose2(1.0, 0.0, 0.0);
    const int user = map->addNode(u);
    topology::Node r;
    r.type = topology::NodeType::Robot;
    r.corrected_pose = geometry::Pose2(1.3, 0.0, 0.0);
    const int robot = map->addNode(r);
    widgets::TopologyItem item;
    item.setMap(map);
    // R-nodes hidden: only the U-node can be picked.
    QCOMPARE(item.nodeAt(QPointF(1.3, 0.0), 0.5), user);
    item.setRobotNodesVisible(true);
    // Shown: the R-node alone under the click is picked, but a U-node in reach wins even if
    // an R-node is nearer, whichever comes first in the map.
    QCOMPARE(item.nodeAt(QPointF(1.5, 0.0), 0.25), robot);
    QCOMPARE(item.nodeAt(QPointF(1.3, 0.0), 0.5), user);
    QCOMPARE(item.nodeAt(QPointF(5.0, 0.0), 0.5), 0);
  }
};

CICERONE_REGISTER_TEST(TopologyItemTest);

#include "topology_item_test.moc"
