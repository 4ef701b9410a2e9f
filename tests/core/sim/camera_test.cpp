#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/texture.h"
#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

sensors::CameraFrame frameAt(World world, const geometry::Pose2& pose, bool visitors = false) {
  world.robot_start = pose;
  SimulatorOptions o;
  o.visitors = visitors;
  o.camera.rate_hz = 10.0;
  Simulator sim(std::move(world), o);
  const auto frames = messagesOf<sensors::CameraFrame>(runFor(sim, 0.1));
  EXPECT_EQ(frames.size(), 1u);
  return frames.empty() ? sensors::CameraFrame{} : frames.front();
}

double channelStddev(const sensors::RgbImage& img) {
  double sum = 0, sum2 = 0;
  for (std::uint8_t v : img.pixels) {
    sum += v;
    sum2 += double(v) * v;
  }
  const double n = double(img.pixels.size());
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

}  // namespace

TEST(Camera, FrameHasTheRightSizeMountAndContent) {
  auto world = loadWorld(worldPath("museum.json"));
  ASSERT_TRUE(world.ok());
  const auto f = frameAt(world.value(), world->robot_start, true);
  ASSERT_TRUE(f.image);
  EXPECT_EQ(f.image->width, 640);
  EXPECT_EQ(f.image->height, 480);
  EXPECT_EQ(f.image->pixels.size(), 640u * 480u * 3u);
  EXPECT_GT(channelStddev(*f.image), 15.0);
  // Optical axis (camera z) looks to the right of the heading, level, at the mount height.
  const Eigen::Vector3d z = f.T_base_camera.linear().col(2);
  EXPECT_NEAR(z.x(), 0.0, 1e-12);
  EXPECT_NEAR(z.y(), -1.0, 1e-12);
  EXPECT_NEAR(f.T_base_camera.linear().col(1).z(), -1.0, 1e-12);  // y down
  EXPECT_NEAR(f.T_base_camera.translation().z(), 1.2, 1e-12);
  writePpm(std::string(CICERONE_ARTIFACTS_DIR) + "/sim_camera_museum_start.ppm", *f.image);
  // Views to look at by hand: the table and chairs of room A, the pillars of room D.
  const auto a = frameAt(world.value(), {6.5, 3.0, -1.5707963}, true);
  const auto d = frameAt(world.value(), {5.0, 9.3, 3.14159265}, true);
  ASSERT_TRUE(a.image && d.image);
  EXPECT_GT(channelStddev(*a.image), 15.0);
  EXPECT_GT(channelStddev(*d.image), 15.0);
  writePpm(std::string(CICERONE_ARTIFACTS_DIR) + "/sim_camera_museum_room_a.ppm", *a.image);
  writePpm(std::string(CICERONE_ARTIFACTS_DIR) + "/sim_camera_museum_room_d.ppm", *d.image);
}

TEST(Camera, ShowsThePaintingTheRobotFaces) {
  auto world = loadWorld(worldPath("corridor.json"));
  ASSERT_TRUE(world.ok());
  const World& w = world.value();
  // Find a painting on the south wall (segment 3, running from x = 20 to x = 0 at y = 0).
  const Painting* painting = nullptr;
  for (const Painting& p : w.paintings) {
    if (p.segment == 3) painting = &p;
  }
  ASSERT_NE(painting, nullptr);
  const double u = painting->offset + 0.5 * painting->width;  // its centre, along the segment
  const double x = 20.0 - u;
  // Robot in the middle of the corridor heading +x: the camera looks at the south wall, 1 m off.
  const auto f = frameAt(w, {x, 1.0, 0.0});
  ASSERT_TRUE(f.image);
  writePpm(std::string(CICERONE_ARTIFACTS_DIR) + "/sim_camera_painting.ppm", *f.image);

  // Where the painting's centre projects: column cx, row cy + (1.2 - z) * fy / 1.0.
  const double z = painting->bottom + 0.5 * painting->height;
  const int row = int(std::lround(f.intrinsics.cy + (1.2 - z) * f.intrinsics.fy));
  const int col = int(std::lround(f.intrinsics.cx));
  const sensors::RgbImage tex = renderWallSegmentTexture(w, w.walls[0], 3, 100.0);
  const int tx = int(u * 100.0), ty = int((w.walls[0].height - z) * 100.0);
  // The camera pixel matches the wall texture at that point (nearest within a few texels).
  int best = 1 << 30;
  const std::uint8_t* c = f.image->row(row) + 3 * col;
  for (int dy = -3; dy <= 3; ++dy) {
    for (int dx = -3; dx <= 3; ++dx) {
      const std::uint8_t* t = tex.row(ty + dy) + 3 * (tx + dx);
      best = std::min(best, std::abs(c[0] - t[0]) + std::abs(c[1] - t[1]) + std::abs(c[2] - t[2]));
    }
  }
  EXPECT_LT(best, 30);
  // The painting's area is not plaster: it differs in colour from the bare wall beside it.
  const int plain_col =
      int(std::lround(f.intrinsics.cx + (painting->width * 0.5 + 0.5) * f.intrinsics.fx));
  const std::uint8_t* wall = f.image->row(row) + 3 * std::min(plain_col, 639);
  int differs = 0;
  for (int dx = -20; dx <= 20; dx += 4) {
    const std::uint8_t* p = f.image->row(row) + 3 * (col + dx);
    differs += std::abs(p[0] - wall[0]) + std::abs(p[1] - wall[1]) + std::abs(p[2] - wall[2]) > 40;
  }
  EXPECT_GE(differs, 5);
}

TEST(Camera, PeopleOccludeTheWall) {
  auto world = loadWorld(worldPath("corridor.json"));
  ASSERT_TRUE(world.ok());
  World w = world.value();
  // The curator stands 0.6 m to the robot's right: she fills the middle of the side camera's view.
  w.tours.clear();
  w.curator_start = {10.0, 0.4};
  w.robot_start = {10.0, 1.2, 0.0};
  const auto with = frameAt(w, w.robot_start);
  w.curator_start = {-5.0, 1.0};
  const auto without = frameAt(w, w.robot_start);
  ASSERT_TRUE(with.image && without.image);
  writePpm(std::string(CICERONE_ARTIFACTS_DIR) + "/sim_camera_person.ppm", *with.image);
  int changed = 0;
  for (int y = 100; y < 400; y += 10) {
    const std::uint8_t* a = with.image->row(y) + 3 * 320;
    const std::uint8_t* b = without.image->row(y) + 3 * 320;
    changed += (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2])) > 30;
  }
  EXPECT_GT(changed, 20);
}
