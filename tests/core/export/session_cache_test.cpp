#include "core/export/session_cache.h"

#include <gtest/gtest.h>
#include <SQLiteCpp/SQLiteCpp.h>

#include "core/export/curator_edits.h"
#include "model_fixtures.h"

namespace cicerone::exporting {
namespace {

std::shared_ptr<const topology::NodeViews> lookAround() {
  auto views = std::make_shared<topology::NodeViews>();
  views->complete = true;
  for (int k = 0; k < 8; ++k) {
    topology::NodeView v;
    v.heading = k * M_PI / 4;
    v.T_start_base = {0.01 * k, -0.01 * k, v.heading};
    auto frame = std::make_shared<sensors::CameraFrame>();
    frame->timestamp = 10.0 + k;
    auto image = std::make_shared<sensors::RgbImage>(32, 24);
    for (auto& p : image->pixels) p = std::uint8_t(40 + 20 * k);  // flat: JPEG keeps it
    frame->image = image;
    v.image = frame;
    auto scan = std::make_shared<sensors::LaserScan>();
    scan->timestamp = 10.0 + k;
    scan->ranges.assign(181, 2.0f + 0.1f * float(k));
    v.scan = scan;
    views->views.push_back(v);
  }
  return views;
}

TEST(SessionCache, ResultsComeBackAsTheyWereSaved) {
  const std::string path = fixtures::scratchDir("cache") + "/s.cicerone";
  SessionResults saved = fixtures::smallRoom();
  ASSERT_TRUE(saved.topology.setViews(1, lookAround()));
  {
    auto store = io::SessionStore::create(path);
    ASSERT_TRUE(store.ok());
    ASSERT_TRUE(saveResults(**store, saved, 42).ok());
    ASSERT_TRUE(saveResults(**store, saved, 43).ok());  // views are written once, kept
  }
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
  ASSERT_TRUE(store.ok());
  std::int64_t covered = 0;
  auto loaded = loadResults(**store, &covered);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(covered, 43);
  EXPECT_EQ(loaded->title, saved.title);
  ASSERT_EQ(loaded->trajectory.size(), saved.trajectory.size());
  EXPECT_EQ(loaded->trajectory[7].timestamp, saved.trajectory[7].timestamp);
  EXPECT_EQ(loaded->trajectory[7].pose.y(), saved.trajectory[7].pose.y());
  ASSERT_TRUE(loaded->occupancy);
  EXPECT_EQ(*loaded->occupancy->pixels, *saved.occupancy->pixels);  // PNG: lossless
  EXPECT_EQ(loaded->occupancy->origin, saved.occupancy->origin);
  EXPECT_EQ(loaded->plan.walls.size(), saved.plan.walls.size());
  ASSERT_EQ(loaded->topology.nodes().size(), 3u);
  const topology::Node* fresco = loaded->topology.find(3);
  ASSERT_TRUE(fresco);
  EXPECT_EQ(fresco->label, "Fresco of the Annunciation");
  // The look-around comes back with the node: 8 stops, their images and scans.
  const topology::Node* entrance = loaded->topology.find(1);
  ASSERT_TRUE(entrance && entrance->views);
  EXPECT_TRUE(entrance->views->complete);
  ASSERT_EQ(entrance->views->images(), 8);
  const auto& stop = entrance->views->views[5];
  EXPECT_DOUBLE_EQ(stop.heading, 5 * M_PI / 4);
  EXPECT_DOUBLE_EQ(stop.T_start_base.x(), 0.05);
  ASSERT_TRUE(stop.image && stop.image->image && stop.scan);
  EXPECT_NEAR(stop.image->image->pixels[100], 140, 2);
  EXPECT_FLOAT_EQ(stop.scan->ranges[90], 2.5f);
  EXPECT_FALSE(loaded->topology.find(2)->views);
}

TEST(SessionCache, TheCuratorsEditsInForceApplyOnTop) {
  const std::string path = fixtures::scratchDir("edits") + "/s.cicerone";
  auto store = io::SessionStore::create(path);
  ASSERT_TRUE(store.ok());
  const SessionResults computed = fixtures::smallRoom();
  ASSERT_TRUE(saveResults(**store, computed, 1).ok());
  CuratorHistory history;
  history.edits.emplace_back(topology::TopologyEdit{topology::RelabelEdit{1, "Ingresso", topology::NodeCategory::Door, ""}});
  history.edits.emplace_back(modeling::PlanEdit{modeling::edit::DeleteWall{4}});
  history.edits.emplace_back(topology::TopologyEdit{topology::RemoveNodeEdit{3}});  // undone
  history.applied = 2;
  ASSERT_TRUE((*store)->setEditHistory(kUndoLayer, encodeHistory(history)).ok());
  auto results = loadResults(**store);
  ASSERT_TRUE(results.ok());
  ASSERT_TRUE(applyCuratorEdits(**store, *results).ok());
  EXPECT_EQ(results->topology.find(1)->label, "Ingresso");
  EXPECT_TRUE(results->topology.find(3));  // its removal was undone
  EXPECT_EQ(results->plan.walls.size(), computed.plan.walls.size() - 1);
  EXPECT_FALSE(results->plan.findWall(4));
}

TEST(SessionCache, AGarbledCacheIsAnErrorThatSaysSo) {
  const std::string path = fixtures::scratchDir("garbled") + "/s.cicerone";
  {
    auto store = io::SessionStore::create(path);
    ASSERT_TRUE(store.ok());
    ASSERT_TRUE(saveResults(**store, fixtures::smallRoom(), 1).ok());
  }
  {
    SQLite::Database db(path, SQLite::OPEN_READWRITE);
    db.exec("UPDATE results SET body = x'0102' WHERE name = 'occupancy'");
  }
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
  ASSERT_TRUE(store.ok());
  auto loaded = loadResults(**store);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("occupancy"), std::string::npos);
  EXPECT_NE(loaded.error().message.find(path), std::string::npos);
}

// A plan from the offline re-optimisation keeps the trajectory it came from; a plan saved later
// from the live map clears it (each belongs to the other).
TEST(SessionCache, APlansRefinedTrajectoryGoesAndComesWithIt) {
  const std::string path = fixtures::scratchDir("cache_refined") + "/s.cicerone";
  const SessionResults saved = fixtures::smallRoom();
  std::vector<TrajectoryPose> refined = saved.trajectory;
  for (auto& p : refined) p.pose = geometry::Pose2(p.pose.x() + 0.05, p.pose.y(), p.pose.theta());
  {
    auto store = io::SessionStore::create(path);
    ASSERT_TRUE(store.ok());
    ASSERT_TRUE(saveResults(**store, saved, 42).ok());
    ASSERT_TRUE(saveComputedPlan(**store, saved.plan, refined, 42).ok());
  }
  {
    auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
    ASSERT_TRUE(store.ok());
    auto loaded = loadResults(**store);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_EQ(loaded->refined_trajectory.size(), refined.size());
    EXPECT_EQ(loaded->refined_trajectory[3].pose.x(), refined[3].pose.x());
    EXPECT_EQ(loaded->trajectory[3].pose.x(), saved.trajectory[3].pose.x());  // the live one untouched
  }
  {
    auto store = io::SessionStore::open(path);
    ASSERT_TRUE(store.ok());
    ASSERT_TRUE(saveComputedPlan(**store, saved.plan, {}, 43).ok());
  }
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
  ASSERT_TRUE(store.ok());
  auto loaded = loadResults(**store);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_TRUE(loaded->refined_trajectory.empty());
  EXPECT_EQ(loaded->plan.walls.size(), saved.plan.walls.size());
}

}  // namespace
}  // namespace cicerone::exporting
