#include "core/io/message_codec.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/io/byte_buffer.h"

namespace cicerone::io {
namespace {

// Bumped when a record's layout changes; decoders keep reading the older layouts.
constexpr std::uint8_t kRecordVersion = 1;

void putPose2(ByteWriter& w, const geometry::Pose2& p) {
  w.put(p.x());
  w.put(p.y());
  w.put(p.theta());
}

geometry::Pose2 getPose2(ByteReader& r) {
  const double x = r.get<double>(), y = r.get<double>(), theta = r.get<double>();
  return {x, y, theta};
}

void putVector2(ByteWriter& w, const Eigen::Vector2d& v) {
  w.put(v.x());
  w.put(v.y());
}

Eigen::Vector2d getVector2(ByteReader& r) {
  const double x = r.get<double>(), y = r.get<double>();
  return {x, y};
}

void encode(ByteWriter& w, const sensors::LaserScan& s, const ImageCoding&) {
  w.put(s.timestamp);
  w.putString(s.sensor);
  w.put(s.angle_min);
  w.put(s.angle_increment);
  w.put(s.range_min);
  w.put(s.range_max);
  w.putVector(s.ranges);
  putPose2(w, s.T_base_laser);
  w.put<std::uint8_t>(s.has_odometry_pose ? 1 : 0);
  putPose2(w, s.odometry_pose);
}

void encode(ByteWriter& w, const sensors::Odometry& o, const ImageCoding&) {
  w.put(o.timestamp);
  putPose2(w, o.pose);
  w.put(o.linear_velocity);
  w.put(o.angular_velocity);
}

void encode(ByteWriter& w, const sensors::CameraFrame& f, const ImageCoding& coding) {
  w.put(f.timestamp);
  w.putString(f.camera);
  const auto& k = f.intrinsics;
  w.put<std::int32_t>(k.width);
  w.put<std::int32_t>(k.height);
  for (double v : {k.fx, k.fy, k.cx, k.cy}) w.put(v);
  for (int i = 0; i < 16; ++i) w.put(f.T_base_camera.matrix()(i / 4, i % 4));
  const sensors::RgbImage empty;
  const sensors::RgbImage& image = f.image ? *f.image : empty;
  w.put<std::int32_t>(image.width);
  w.put<std::int32_t>(image.height);
  if (coding.format == ImageCoding::Format::Raw || image.pixels.empty()) {
    w.put(ImageCoding::Format::Raw);
    w.putVector(image.pixels);
    return;
  }
  // OpenCV wants BGR; the wrap does not copy, the conversion does (once).
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> bytes;
  if (coding.format == ImageCoding::Format::Png) {
    cv::imencode(".png", bgr, bytes, {cv::IMWRITE_PNG_COMPRESSION, 1});
  } else {
    cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, coding.jpeg_quality});
  }
  w.put(coding.format);
  w.putVector(bytes);
}

void encode(ByteWriter& w, const sensors::Inclination& i, const ImageCoding&) {
  w.put(i.timestamp);
  w.put(i.roll);
  w.put(i.pitch);
}

void encode(ByteWriter& w, const sensors::SonarRing& s, const ImageCoding&) {
  w.put(s.timestamp);
  w.put<std::uint32_t>(std::uint32_t(s.T_base_sonar.size()));
  for (const auto& p : s.T_base_sonar) putPose2(w, p);
  w.putVector(s.ranges);
  w.put(s.max_range);
}

void encode(ByteWriter& w, const sensors::GroundTruth& g, const ImageCoding&) {
  w.put(g.timestamp);
  putPose2(w, g.robot);
  w.put<std::uint8_t>(g.robot_in_collision ? 1 : 0);
  w.put<std::uint32_t>(std::uint32_t(g.people.size()));
  for (const auto& p : g.people) {
    w.put<std::int32_t>(p.id);
    w.put<std::uint8_t>(p.is_curator ? 1 : 0);
    for (const auto* v : {&p.position, &p.velocity, &p.left_leg, &p.right_leg}) putVector2(w, *v);
  }
}

void encode(ByteWriter& w, const sensors::CuratorEvent& e, const ImageCoding&) {
  w.put(e.timestamp);
  w.put<std::int32_t>(int(e.kind));
  w.putString(e.label);
  w.putString(e.category);
  w.putString(e.notes);
  w.put(e.x);
  w.put(e.y);
  w.put<std::int32_t>(e.target_id);
}

// ---- decoding: each returns false when the record makes no sense ----

bool decode(ByteReader& r, sensors::LaserScan& s) {
  s.timestamp = r.get<double>();
  s.sensor = r.getString();
  s.angle_min = r.get<float>();
  s.angle_increment = r.get<float>();
  s.range_min = r.get<float>();
  s.range_max = r.get<float>();
  s.ranges = r.getVector<float>();
  s.T_base_laser = getPose2(r);
  s.has_odometry_pose = r.get<std::uint8_t>() != 0;
  s.odometry_pose = getPose2(r);
  return true;
}

bool decode(ByteReader& r, sensors::Odometry& o) {
  o.timestamp = r.get<double>();
  o.pose = getPose2(r);
  o.linear_velocity = r.get<double>();
  o.angular_velocity = r.get<double>();
  return true;
}

bool decode(ByteReader& r, sensors::CameraFrame& f) {
  f.timestamp = r.get<double>();
  f.camera = r.getString();
  auto& k = f.intrinsics;
  k.width = r.get<std::int32_t>();
  k.height = r.get<std::int32_t>();
  for (double* v : {&k.fx, &k.fy, &k.cx, &k.cy}) *v = r.get<double>();
  for (int i = 0; i < 16; ++i) f.T_base_camera.matrix()(i / 4, i % 4) = r.get<double>();
  const int width = r.get<std::int32_t>();
  const int height = r.get<std::int32_t>();
  const auto format = r.get<ImageCoding::Format>();
  const std::vector<std::uint8_t> bytes = r.getVector<std::uint8_t>();
  if (r.failed() || width < 0 || height < 0 || width > 16384 || height > 16384) return false;
  auto image = std::make_shared<sensors::RgbImage>();
  if (format == ImageCoding::Format::Raw) {
    if (bytes.size() != std::size_t(width) * std::size_t(height) * 3) return false;
    image->width = width;
    image->height = height;
    image->pixels = bytes;
  } else if (format == ImageCoding::Format::Png || format == ImageCoding::Format::Jpeg) {
    const cv::Mat bgr = cv::imdecode(bytes, cv::IMREAD_COLOR);
    if (bgr.empty() || bgr.cols != width || bgr.rows != height) return false;
    *image = sensors::RgbImage(width, height);
    cv::Mat rgb(height, width, CV_8UC3, image->pixels.data());
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  } else {
    return false;
  }
  f.image = std::move(image);
  return true;
}

bool decode(ByteReader& r, sensors::Inclination& i) {
  i.timestamp = r.get<double>();
  i.roll = r.get<double>();
  i.pitch = r.get<double>();
  return true;
}

bool decode(ByteReader& r, sensors::SonarRing& s) {
  s.timestamp = r.get<double>();
  const auto n = r.get<std::uint32_t>();
  if (r.failed() || n > 1024) return false;
  s.T_base_sonar.resize(n);
  for (auto& p : s.T_base_sonar) p = getPose2(r);
  s.ranges = r.getVector<float>();
  s.max_range = r.get<float>();
  return s.ranges.size() == n;
}

bool decode(ByteReader& r, sensors::GroundTruth& g) {
  g.timestamp = r.get<double>();
  g.robot = getPose2(r);
  g.robot_in_collision = r.get<std::uint8_t>() != 0;
  const auto n = r.get<std::uint32_t>();
  if (r.failed() || n > 10000) return false;
  g.people.resize(n);
  for (auto& p : g.people) {
    p.id = r.get<std::int32_t>();
    p.is_curator = r.get<std::uint8_t>() != 0;
    for (auto* v : {&p.position, &p.velocity, &p.left_leg, &p.right_leg}) *v = getVector2(r);
  }
  return true;
}

bool decode(ByteReader& r, sensors::CuratorEvent& e) {
  e.timestamp = r.get<double>();
  const int kind = r.get<std::int32_t>();
  if (kind < 0 || kind > int(sensors::CuratorEvent::Kind::StopCompletion)) return false;
  e.kind = sensors::CuratorEvent::Kind(kind);
  e.label = r.getString();
  e.category = r.getString();
  e.notes = r.getString();
  e.x = r.get<double>();
  e.y = r.get<double>();
  e.target_id = r.get<std::int32_t>();
  return true;
}

template <typename T>
Result<sensors::Message> decodeAs(ByteReader& r, const std::string& where, const char* what) {
  T value;
  const bool sensible = decode(r, value);
  if (!sensible || r.failed() || !r.atEnd()) {
    return Error{where + ": the " + what + " record is " +
                 (r.failed() ? "cut short" : !sensible ? "garbled" : "longer than its layout") +
                 " (at byte " + std::to_string(r.position()) + ")"};
  }
  return sensors::Message(std::move(value));
}

}  // namespace

MessageKind kindOf(const sensors::Message& message) {
  return std::visit(
      [](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, sensors::LaserScan>) return MessageKind::LaserScan;
        if constexpr (std::is_same_v<T, sensors::Odometry>) return MessageKind::Odometry;
        if constexpr (std::is_same_v<T, sensors::CameraFrame>) return MessageKind::CameraFrame;
        if constexpr (std::is_same_v<T, sensors::Inclination>) return MessageKind::Inclination;
        if constexpr (std::is_same_v<T, sensors::SonarRing>) return MessageKind::SonarRing;
        if constexpr (std::is_same_v<T, sensors::GroundTruth>) return MessageKind::GroundTruth;
        if constexpr (std::is_same_v<T, sensors::CuratorEvent>) return MessageKind::CuratorEvent;
      },
      message);
}

std::vector<std::uint8_t> encodeMessage(const sensors::Message& message, const ImageCoding& images) {
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  w.put(kRecordVersion);
  std::visit([&](const auto& v) { encode(w, v, images); }, message);
  return out;
}

Result<sensors::Message> decodeMessage(MessageKind kind, const std::uint8_t* data, std::size_t size,
                                       const std::string& where) {
  ByteReader r(data, size);
  const auto version = r.get<std::uint8_t>();
  if (r.failed()) return Error{where + ": empty record"};
  if (version != kRecordVersion) {
    return Error{where + ": record layout " + std::to_string(version) +
                 " is newer than this Cicerone reads (" + std::to_string(kRecordVersion) + ")"};
  }
  switch (kind) {
    case MessageKind::LaserScan: return decodeAs<sensors::LaserScan>(r, where, "laser scan");
    case MessageKind::Odometry: return decodeAs<sensors::Odometry>(r, where, "odometry");
    case MessageKind::CameraFrame: return decodeAs<sensors::CameraFrame>(r, where, "camera image");
    case MessageKind::Inclination: return decodeAs<sensors::Inclination>(r, where, "inclination");
    case MessageKind::SonarRing: return decodeAs<sensors::SonarRing>(r, where, "sonar");
    case MessageKind::GroundTruth: return decodeAs<sensors::GroundTruth>(r, where, "ground truth");
    case MessageKind::CuratorEvent: return decodeAs<sensors::CuratorEvent>(r, where, "curator command");
  }
  return Error{where + ": unknown record kind " + std::to_string(int(kind))};
}

}  // namespace cicerone::io
