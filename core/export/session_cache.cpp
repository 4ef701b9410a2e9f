#include "core/export/session_cache.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <limits>

#include "core/io/byte_buffer.h"
#include "core/io/message_codec.h"
#include "core/export/curator_edits.h"
#include "core/modeling/plan_json.h"
#include "core/topology/hybrid_map_json.h"

namespace cicerone::exporting {
namespace {

constexpr std::uint8_t kVersion = 1;

std::vector<std::uint8_t> encodeTrajectory(const std::vector<TrajectoryPose>& trajectory) {
  std::vector<std::uint8_t> out;
  io::ByteWriter w(out);
  w.put(kVersion);
  w.put<std::uint32_t>(std::uint32_t(trajectory.size()));
  for (const auto& p : trajectory) {
    w.put(p.timestamp);
    w.put(p.pose.x());
    w.put(p.pose.y());
    w.put(p.pose.theta());
  }
  return out;
}

bool decodeTrajectory(const std::vector<std::uint8_t>& bytes, std::vector<TrajectoryPose>& out) {
  io::ByteReader r(bytes.data(), bytes.size());
  if (r.get<std::uint8_t>() != kVersion) return false;
  const auto n = r.get<std::uint32_t>();
  if (r.failed() || std::size_t(n) * 32 != bytes.size() - r.position()) return false;
  out.resize(n);
  for (auto& p : out) {
    p.timestamp = r.get<double>();
    const double x = r.get<double>(), y = r.get<double>(), theta = r.get<double>();
    p.pose = {x, y, theta};
  }
  return !r.failed();
}

// The occupancy image as a lossless grey PNG: a 100 m × 100 m map at 5 cm is 4 MB raw and a
// few hundred kB as PNG, and any image tool can look at it.
std::vector<std::uint8_t> encodeOccupancy(const slam::CompositeImage& image) {
  std::vector<std::uint8_t> out;
  io::ByteWriter w(out);
  w.put(kVersion);
  w.put<std::int32_t>(image.width);
  w.put<std::int32_t>(image.height);
  w.put(image.resolution);
  w.put(image.origin.x());
  w.put(image.origin.y());
  w.put<std::uint64_t>(image.submaps);
  std::vector<std::uint8_t> png;
  if (image.width > 0 && image.height > 0 && image.pixels) {
    const cv::Mat grey(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.pixels->data()));
    cv::imencode(".png", grey, png, {cv::IMWRITE_PNG_COMPRESSION, 3});
  }
  w.putVector(png);
  return out;
}

bool decodeOccupancy(const std::vector<std::uint8_t>& bytes, slam::CompositeImage& image) {
  io::ByteReader r(bytes.data(), bytes.size());
  if (r.get<std::uint8_t>() != kVersion) return false;
  image.width = r.get<std::int32_t>();
  image.height = r.get<std::int32_t>();
  image.resolution = r.get<double>();
  const double ox = r.get<double>(), oy = r.get<double>();
  image.origin = {ox, oy};
  image.submaps = r.get<std::uint64_t>();
  const auto png = r.getVector<std::uint8_t>();
  if (r.failed() || !r.atEnd() || image.width < 0 || image.height < 0 || !(image.resolution > 0)) return false;
  auto pixels = std::make_shared<std::vector<std::uint8_t>>();
  if (image.width > 0 && image.height > 0) {
    const cv::Mat grey = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
    if (grey.cols != image.width || grey.rows != image.height || !grey.isContinuous()) return false;
    pixels->assign(grey.data, grey.data + grey.total());
  }
  image.pixels = std::move(pixels);
  return true;
}

std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

std::string viewsName(int node_id) { return "views/" + std::to_string(node_id); }

// A U-node's look-around: each stop's heading and pose, and its image and scan as journal
// records (the message codec: JPEG images), so that a reviewed session shows them at once.
std::vector<std::uint8_t> encodeViews(const topology::NodeViews& views) {
  std::vector<std::uint8_t> out;
  io::ByteWriter w(out);
  w.put(kVersion);
  w.put<std::uint8_t>(views.complete ? 1 : 0);
  w.put<std::uint32_t>(std::uint32_t(views.views.size()));
  for (const auto& v : views.views) {
    w.put(v.heading);
    w.put(v.T_start_base.x());
    w.put(v.T_start_base.y());
    w.put(v.T_start_base.theta());
    w.putVector(v.image ? io::encodeMessage(*v.image) : std::vector<std::uint8_t>{});
    w.putVector(v.scan ? io::encodeMessage(*v.scan) : std::vector<std::uint8_t>{});
  }
  return out;
}

template <typename T>
std::shared_ptr<const T> decodeRecord(const std::vector<std::uint8_t>& bytes, io::MessageKind kind,
                                      const std::string& where, bool& ok) {
  if (bytes.empty()) return nullptr;
  auto m = io::decodeMessage(kind, bytes.data(), bytes.size(), where);
  if (!m.ok() || !std::holds_alternative<T>(*m)) {
    ok = false;
    return nullptr;
  }
  return std::make_shared<const T>(std::get<T>(std::move(*m)));
}

bool decodeViews(const std::vector<std::uint8_t>& bytes, const std::string& where, topology::NodeViews& views) {
  io::ByteReader r(bytes.data(), bytes.size());
  if (r.get<std::uint8_t>() != kVersion) return false;
  views.complete = r.get<std::uint8_t>() != 0;
  const auto n = r.get<std::uint32_t>();
  if (r.failed() || n > 64) return false;
  bool ok = true;
  views.views.resize(n);
  for (auto& v : views.views) {
    v.heading = r.get<double>();
    const double x = r.get<double>(), y = r.get<double>(), theta = r.get<double>();
    v.T_start_base = {x, y, theta};
    v.image = decodeRecord<sensors::CameraFrame>(r.getVector<std::uint8_t>(), io::MessageKind::CameraFrame, where, ok);
    v.scan = decodeRecord<sensors::LaserScan>(r.getVector<std::uint8_t>(), io::MessageKind::LaserScan, where, ok);
  }
  return ok && !r.failed() && r.atEnd();
}

}  // namespace

std::vector<TrajectoryPose> trajectoryFromSlam(const slam::SlamMapView& slam) {
  std::vector<TrajectoryPose> trajectory;
  trajectory.reserve(slam.trajectory.size());
  for (std::size_t i = 0; i < slam.trajectory.size(); ++i) {
    const double t = i < slam.trajectory_stamps.size() ? slam.trajectory_stamps[i] : 0.0;
    trajectory.push_back({t, slam.trajectory[i]});
  }
  return trajectory;
}

SessionResults resultsFromSlam(const slam::SlamMapView& slam) {
  SessionResults results;
  results.trajectory = trajectoryFromSlam(slam);
  // The composite holds the finished submaps; the others still carry their own pixels.
  std::vector<slam::SubmapImage> parts;
  double resolution = 0.05;
  if (slam.composite && slam.composite->pixels && slam.composite->width > 0) {
    slam::SubmapImage whole;
    whole.width = slam.composite->width;
    whole.height = slam.composite->height;
    whole.resolution = resolution = slam.composite->resolution;
    whole.T_map_grid = {slam.composite->origin.x(), slam.composite->origin.y(), 0.0};
    whole.pixels = slam.composite->pixels;
    parts.push_back(std::move(whole));
  }
  for (const auto& s : slam.submaps) {
    if (!s.pixels) continue;
    resolution = s.resolution;
    parts.push_back(s);
  }
  if (!parts.empty()) {
    auto image = std::make_shared<slam::CompositeImage>(slam::compositeSubmaps(parts, resolution));
    image->submaps = slam.submaps.size();
    results.occupancy = std::move(image);
  }
  return results;
}

Status saveResults(io::SessionStore& store, const SessionResults& results, std::int64_t journal_seq) {
  if (auto s = store.setResult("trajectory", {journal_seq, encodeTrajectory(results.trajectory)}); !s) return s;
  if (results.occupancy) {
    if (auto s = store.setResult("occupancy", {journal_seq, encodeOccupancy(*results.occupancy)}); !s) return s;
  }
  if (!results.topology.nodes().empty()) {
    if (auto s = store.setResult("topology", {journal_seq, bytesOf(topology::hybridMapToJson(results.topology))}); !s)
      return s;
    // Views never change once taken: each is written once.
    for (const auto& node : results.topology.nodes()) {
      if (!node.views || store.hasResult(viewsName(node.id))) continue;
      if (auto s = store.setResult(viewsName(node.id), {journal_seq, encodeViews(*node.views)}); !s) return s;
    }
  }
  if (!results.plan.walls.empty()) {
    if (auto s = saveComputedPlan(store, results.plan, results.refined_trajectory, journal_seq); !s) return s;
  }
  if (!results.title.empty()) return store.setMeta("title", results.title);
  return Ok{};
}

Status saveComputedPlan(io::SessionStore& store, const modeling::FloorPlan& plan,
                        const std::vector<TrajectoryPose>& refined_trajectory, std::int64_t journal_seq) {
  if (auto s = store.setResult("refined_trajectory", {journal_seq, encodeTrajectory(refined_trajectory)}); !s) return s;
  return store.setResult("plan", {journal_seq, bytesOf(modeling::floorPlanToJson(plan))});
}

Result<SessionResults> loadResults(const io::SessionStore& store, std::int64_t* journal_seq) {
  SessionResults results;
  results.title = store.meta("title").value_or("");
  std::int64_t covered = std::numeric_limits<std::int64_t>::max();
  bool any = false;
  auto garbled = [&](const char* name) {
    return Error{store.path() + ": the cached " + std::string(name) + " is garbled (rebuild it from the journal)"};
  };
  if (auto r = store.result("trajectory")) {
    if (!decodeTrajectory(r->body, results.trajectory)) return garbled("trajectory");
    covered = std::min(covered, r->journal_seq);
    any = true;
  }
  if (auto r = store.result("occupancy")) {
    auto image = std::make_shared<slam::CompositeImage>();
    if (!decodeOccupancy(r->body, *image)) return garbled("occupancy map");
    results.occupancy = std::move(image);
    covered = std::min(covered, r->journal_seq);
    any = true;
  }
  if (auto r = store.result("refined_trajectory")) {
    if (!decodeTrajectory(r->body, results.refined_trajectory)) return garbled("refined trajectory");
  }
  if (auto r = store.result("plan")) {
    auto plan = modeling::floorPlanFromJson(std::string(r->body.begin(), r->body.end()),
                                            store.path() + ", cached floor plan");
    if (!plan.ok()) return plan.error();
    results.plan = std::move(*plan);
  }
  if (auto r = store.result("topology")) {
    auto map = topology::hybridMapFromJson(std::string(r->body.begin(), r->body.end()),
                                           store.path() + ", cached hybrid map");
    if (!map.ok()) return map.error();
    results.topology = std::move(map->map);
    covered = std::min(covered, r->journal_seq);
    for (int id : map->nodes_with_views) {
      const auto cached = store.result(viewsName(id));
      if (!cached) continue;  // taken after the last cache: the rebuild brings it
      auto views = std::make_shared<topology::NodeViews>();
      if (!decodeViews(cached->body, store.path() + ", cached views of node " + std::to_string(id), *views))
        return garbled("look-around views");
      results.topology.setViews(id, std::move(views));
    }
  }
  if (journal_seq) *journal_seq = any ? covered : 0;
  return results;
}

Status applyCuratorEdits(const io::SessionStore& store, SessionResults& results) {
  auto stored = store.editHistory(kUndoLayer);
  if (!stored) return stored.error();
  auto history = decodeHistory(*stored, store.path());
  if (!history) return history.error();
  results.topology = topology::withEdits(std::move(results.topology), topologyEditsInForce(*history));
  results.plan = modeling::applyEdits(results.plan, planEditsInForce(*history));
  return Ok{};
}

}  // namespace cicerone::exporting
