#include "core/io/message_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "io_test_util.h"

namespace cicerone::io {
namespace {

using testing::sameMessage;

sensors::Message roundTrip(const sensors::Message& m, const ImageCoding& coding = {}) {
  const auto bytes = encodeMessage(m, coding);
  auto back = decodeMessage(kindOf(m), bytes.data(), bytes.size(), "test");
  EXPECT_TRUE(back.ok()) << (back.ok() ? "" : back.error().message);
  return back.ok() ? *back : sensors::Message{};
}

sensors::LaserScan aScan() {
  sensors::LaserScan s;
  s.timestamp = 1'234'567'890.123456;  // a CARMEN ipc_timestamp: every digit must survive
  s.sensor = "rear";
  s.angle_min = -1.5f;
  s.angle_increment = 0.0175f;
  s.range_min = 0.02f;
  s.range_max = 80.0f;
  s.ranges = {1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 79.99f};
  s.T_base_laser = {0.1, -0.02, 3.1};
  s.has_odometry_pose = true;
  s.odometry_pose = {12.5, -3.25, -0.7};
  return s;
}

sensors::CameraFrame aFrame(int w, int h) {
  sensors::CameraFrame f;
  f.timestamp = 42.5;
  f.camera = "front";
  f.intrinsics.fx = 612.0;
  f.T_base_camera.translate(Eigen::Vector3d(0.2, 0.0, 1.1));
  auto image = std::make_shared<sensors::RgbImage>(w, h);
  // A smooth gradient: JPEG keeps it within a few grey levels.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      image->row(y)[3 * x] = std::uint8_t(x * 255 / w);
      image->row(y)[3 * x + 1] = std::uint8_t(y * 255 / h);
      image->row(y)[3 * x + 2] = 128;
    }
  f.image = image;
  return f;
}

TEST(MessageCodec, ScansAndOdometryComeBackBitForBit) {
  const sensors::Message scan = aScan();
  EXPECT_TRUE(sameMessage(scan, roundTrip(scan)));
  sensors::Odometry o;
  o.timestamp = 7.000001;
  o.pose = {1.0, 2.0, -3.0};
  o.linear_velocity = 0.31;
  o.angular_velocity = -0.2;
  EXPECT_TRUE(sameMessage(o, roundTrip(o)));
}

TEST(MessageCodec, RawAndPngImagesAreExactJpegIsClose) {
  const auto frame = aFrame(64, 48);
  for (auto format : {ImageCoding::Format::Raw, ImageCoding::Format::Png}) {
    const auto back = std::get<sensors::CameraFrame>(roundTrip(frame, {format, 95}));
    ASSERT_TRUE(back.image);
    EXPECT_EQ(back.image->pixels, frame.image->pixels);
    EXPECT_EQ(back.camera, "front");
    EXPECT_EQ(back.intrinsics.fx, 612.0);
    EXPECT_TRUE(back.T_base_camera.isApprox(frame.T_base_camera));
  }
  const auto jpeg = std::get<sensors::CameraFrame>(roundTrip(frame, {ImageCoding::Format::Jpeg, 95}));
  ASSERT_TRUE(jpeg.image);
  ASSERT_EQ(jpeg.image->pixels.size(), frame.image->pixels.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < jpeg.image->pixels.size(); ++i)
    worst = std::max(worst, std::abs(double(jpeg.image->pixels[i]) - frame.image->pixels[i]));
  EXPECT_LE(worst, 12.0);  // the colour channels of a gradient (chroma subsampling)
}

TEST(MessageCodec, EveryOtherKindRoundTrips) {
  sensors::Inclination inc{3.0, 0.01, -0.02};
  auto i2 = std::get<sensors::Inclination>(roundTrip(inc));
  EXPECT_EQ(i2.roll, 0.01);
  EXPECT_EQ(i2.pitch, -0.02);

  sensors::SonarRing ring;
  ring.timestamp = 4.0;
  ring.T_base_sonar = {{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}};
  ring.ranges = {1.5f, std::numeric_limits<float>::infinity()};
  auto r2 = std::get<sensors::SonarRing>(roundTrip(ring));
  ASSERT_EQ(r2.T_base_sonar.size(), 2u);
  EXPECT_EQ(r2.T_base_sonar[1].y(), 0.5);
  EXPECT_TRUE(std::isinf(r2.ranges[1]));

  sensors::GroundTruth truth;
  truth.timestamp = 5.0;
  truth.robot = {1, 2, 0.5};
  truth.robot_in_collision = true;
  truth.people.push_back({7, true, {1, 1}, {0.5, 0}, {0.9, 1.1}, {1.1, 0.9}});
  auto t2 = std::get<sensors::GroundTruth>(roundTrip(truth));
  ASSERT_EQ(t2.people.size(), 1u);
  EXPECT_EQ(t2.people[0].id, 7);
  EXPECT_TRUE(t2.people[0].is_curator);
  EXPECT_EQ(t2.people[0].right_leg.x(), 1.1);
  EXPECT_TRUE(t2.robot_in_collision);

  sensors::CuratorEvent said;
  said.timestamp = 6.0;
  said.kind = sensors::CuratorEvent::Kind::NodeHere;
  said.label = "Sala delle Muse";
  said.category = "room";
  said.notes = "two doors\nnorth side";
  auto s2 = std::get<sensors::CuratorEvent>(roundTrip(said));
  EXPECT_EQ(s2.kind, sensors::CuratorEvent::Kind::NodeHere);
  EXPECT_EQ(s2.label, said.label);
  EXPECT_EQ(s2.notes, said.notes);
}

TEST(MessageCodec, EveryTruncationIsAnErrorNeverACrash) {
  std::vector<sensors::Message> all = {aScan(), aFrame(16, 8), sensors::Odometry{}, sensors::CuratorEvent{}};
  for (const auto& m : all) {
    const auto bytes = encodeMessage(m);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      auto back = decodeMessage(kindOf(m), bytes.data(), n, "session.cicerone, journal record 9");
      ASSERT_FALSE(back.ok()) << "cut at " << n << " of " << bytes.size();
      EXPECT_NE(back.error().message.find("journal record 9"), std::string::npos) << back.error().message;
    }
  }
}

TEST(MessageCodec, GarbledBytesAreRejectedOrDecodedNeverACrash) {
  std::mt19937 rng(3);
  const auto scan = encodeMessage(aScan());
  const auto frame = encodeMessage(aFrame(16, 8), {ImageCoding::Format::Png, 95});
  int rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    auto bytes = trial % 2 ? scan : frame;
    const int flips = 1 + int(rng() % 8);
    for (int f = 0; f < flips; ++f) bytes[rng() % bytes.size()] = std::uint8_t(rng());
    const auto kind = MessageKind(1 + int(rng() % 8));  // 8 is no kind at all
    auto back = decodeMessage(kind, bytes.data(), bytes.size(), "fuzz");
    if (!back.ok()) ++rejected;
  }
  EXPECT_GT(rejected, 1500);  // most garbles change a length or the kind
}

TEST(MessageCodec, ANewerRecordLayoutIsNamedAsSuch) {
  auto bytes = encodeMessage(sensors::Odometry{});
  bytes[0] = 99;
  auto back = decodeMessage(MessageKind::Odometry, bytes.data(), bytes.size(), "s.cicerone, journal record 1");
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().message.find("newer"), std::string::npos);
}

}  // namespace
}  // namespace cicerone::io
