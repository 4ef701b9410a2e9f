// The direct method of wall texturing (#7) against the simulator's ground-truth wall textures.
// The robot drives past every wall face that it can reach (1.5 m off, or half the free space in
// front of the face when that is less), its side camera taking an image every 8 cm (0.4 m/s at
// 5 Hz); the floor plan is the world's true walls. Measured per world and pose source:
//  - coverage: textured share of the wall area that some camera saw (frustum and occlusion);
//  - placement: 64 x 64 texel patches of the texture located in the ground truth (upsampled to
//    the texture's grid) by NCC with a parabolic sub-pixel peak; the displacement of each patch
//    from where it belongs, median and 95th percentile, in texture pixels (2 mm).
// Pose sources: ground truth; the error SLAM left in a simulated guided tour, measured against
// the truth after one rigid fit (which a plan from the same map shares) and replayed by distance
// travelled in the robot's frame: the live map's (tests/bench/data/museum_tour_live_slam_error.csv)
// and the offline re-optimisation's that `floorplan --session` extracts the plan from and
// `texture --session` poses the images by (museum_tour_offline_slam_error.csv); and a synthetic
// slowly varying error of 4.3 cm per axis (the museum corridor's live error before any rigid
// fit, docs/slam.md), three times the tour's live error.
// Each is textured by every way of placing the images on its own: the direct method (where the
// poses say), the refinement on the wall (TexturingOptions::align_images) and the feature
// mosaic (mosaic_images); and by the default, which tries all three and keeps, per face, the one
// with the smallest misregistration measured from the images ("best"). With --method all, the
// choice is then judged against the truth: how often it kept the way with the smallest true
// placement error on the face, and what it cost when it did not.
// Run by hand:  build/default/tests/bench/bench_wall_texture [--out DIR] [--step M] [--world NAME] [--faces]
//                 [--poses gt|live|offline|synthetic|all] [--method direct|aligned|mosaic|best|all]
//                 [--error-parts along,across,heading]   (which parts of a measured error are applied)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/pose3.h"
#include "core/sim/camera_renderer.h"
#include "core/sim/static_scene.h"
#include "core/sim/texture.h"
#include "core/sim/world.h"
#include "core/texturing/texture_files.h"
#include "core/texturing/texture_plan.h"

using namespace cicerone;

namespace {

constexpr int kPatch = 64;     // texels (12.8 cm at 2 mm)
constexpr int kSearch = 40;    // texels either way (8 cm)
constexpr double kMinPeak = 0.6;

struct SegmentRef {
  int wall = 0, segment = 0;
};

/// The true walls as a floor plan: one wall per polyline segment, id = its index + 1.
modeling::FloorPlan truePlan(const sim::World& world, std::vector<SegmentRef>& refs) {
  modeling::FloorPlan plan;
  for (size_t w = 0; w < world.walls.size(); ++w) {
    const auto& poly = world.walls[w].polyline;
    for (size_t s = 0; s + 1 < poly.size(); ++s) {
      modeling::Wall wall;
      wall.id = int(plan.walls.size()) + 1;
      wall.a = poly[s];
      wall.b = poly[s + 1];
      wall.height = world.walls[w].height;
      plan.walls.push_back(wall);
      refs.push_back({int(w), int(s)});
    }
  }
  return plan;
}

/// Inside the building: every direction meets a wall.
bool inside(const sim::StaticScene& scene, const Eigen::Vector2d& p) {
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4.0;
    if (scene.castRay(p, {std::cos(a), std::sin(a)}, 60.0, 0.0, false).kind == sim::RayHit::Kind::None) return false;
  }
  return true;
}

/// Robot poses driving past every face: the camera (90 degrees right) looks at the face.
std::vector<geometry::Pose2> drivePoses(const modeling::FloorPlan& plan, const sim::StaticScene& scene, double step) {
  std::vector<geometry::Pose2> poses;
  for (const auto& wall : plan.walls) {
    const Eigen::Vector2d d = wall.direction();
    for (const double side : {1.0, -1.0}) {  // left, right
      const Eigen::Vector2d n = side * Eigen::Vector2d(-d.y(), d.x());
      const Eigen::Vector2d mid = 0.5 * (wall.a + wall.b) + 0.01 * n;
      const auto hit = scene.castRay(mid, n, 60.0, 0.0, true);
      if (hit.kind == sim::RayHit::Kind::None || hit.t < 1.0) continue;
      const double offset = std::min(1.5, 0.5 * hit.t);
      const Eigen::Vector2d heading = side > 0 ? d : Eigen::Vector2d(-d);
      const double theta = std::atan2(heading.y(), heading.x());
      const double length = wall.length();
      for (double s = 0.0; s <= length; s += step) {
        const double along = side > 0 ? s : length - s;  // in driving order
        const Eigen::Vector2d p = wall.a + d * along + n * offset;
        if (scene.clearance(p, 1.0, 2.0) < 0.35 || !inside(scene, p)) continue;
        poses.emplace_back(p.x(), p.y(), theta);
      }
    }
  }
  return poses;
}

/// A slowly varying pose error (first-order autoregressive, correlation length `corr` metres
/// of travel), stationary standard deviations sigma_xy and sigma_theta.
std::vector<geometry::Pose2> withSlamError(const std::vector<geometry::Pose2>& poses, double step, double sigma_xy,
                                           double sigma_theta, double corr, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const double rho = std::exp(-step / corr), k = std::sqrt(1.0 - rho * rho);
  double ex = sigma_xy * g(rng), ey = sigma_xy * g(rng), et = sigma_theta * g(rng);
  std::vector<geometry::Pose2> out;
  for (const auto& p : poses) {
    ex = rho * ex + k * sigma_xy * g(rng);
    ey = rho * ey + k * sigma_xy * g(rng);
    et = rho * et + k * sigma_theta * g(rng);
    out.emplace_back(p.x() + ex, p.y() + ey, p.theta() + et);
  }
  return out;
}

/// A pose error measured along a real run: by distance travelled, in the robot's frame.
struct ErrorSample {
  double travel = 0.0, along = 0.0, across = 0.0, heading = 0.0;
};

std::vector<ErrorSample> readErrorTrace(const std::string& path) {
  std::vector<ErrorSample> trace;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    ErrorSample e;
    if (line.empty() || line[0] == '#' ||
        std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &e.travel, &e.along, &e.across, &e.heading) != 4)
      continue;
    trace.push_back(e);
  }
  return trace;
}

/// The measured error replayed along the drive, one `step` of travel per image; back and forth
/// over the trace when the drive is longer (no jump where it turns).
/// Which parts of the measured error are applied (--error-parts along,across,heading): to see
/// what each costs.
struct ErrorParts {
  bool along = true, across = true, heading = true;
};

std::vector<geometry::Pose2> withMeasuredError(const std::vector<geometry::Pose2>& poses, double step,
                                               const std::vector<ErrorSample>& trace, const ErrorParts& parts) {
  const double length = trace.back().travel;
  std::vector<geometry::Pose2> out;
  for (size_t k = 0; k < poses.size(); ++k) {
    double s = std::fmod(double(k) * step, 2.0 * length);
    if (s > length) s = 2.0 * length - s;
    const auto j = size_t(std::lower_bound(trace.begin(), trace.end(), s,
                                           [](const ErrorSample& e, double v) { return e.travel < v; }) -
                          trace.begin());
    const ErrorSample& b = trace[std::min(j, trace.size() - 1)];
    const ErrorSample& a = trace[j == 0 ? 0 : j - 1];
    const double w = b.travel > a.travel ? (s - a.travel) / (b.travel - a.travel) : 1.0;
    const double along = parts.along ? a.along + w * (b.along - a.along) : 0.0;
    const double across = parts.across ? a.across + w * (b.across - a.across) : 0.0;
    const double heading = parts.heading ? a.heading + w * (b.heading - a.heading) : 0.0;
    const auto& p = poses[k];
    const double c = std::cos(p.theta()), si = std::sin(p.theta());
    out.emplace_back(p.x() + c * along - si * across, p.y() + si * along + c * across, p.theta() + heading);
  }
  return out;
}

cv::Mat greyOf(const sensors::RgbImage& image) {
  cv::Mat grey;
  cv::cvtColor(cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data())), grey,
               cv::COLOR_RGB2GRAY);
  return grey;
}

double parabola(double l, double c, double r) {
  const double den = l - 2.0 * c + r;
  return std::abs(den) < 1e-12 ? 0.0 : std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
}

struct Placement {
  std::vector<double> displacement;  // texels
  std::vector<double> dx, dy;        // texels, signed
  int tried = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// The displacements once the face's median displacement is taken away: how well the images
/// agree with each other on the face, whatever single translation the whole face is off by.
std::vector<double> relativeToFace(const Placement& p) {
  const double mx = median(p.dx), my = median(p.dy);
  std::vector<double> out;
  for (size_t k = 0; k < p.dx.size(); ++k) out.push_back(std::hypot(p.dx[k] - mx, p.dy[k] - my));
  return out;
}

/// Locates the face's fully textured patches in the ground truth of its segment.
void placePatches(const texturing::FaceTexture& face, const sensors::RgbImage& truth_rgb, Placement& out) {
  const cv::Mat tex = greyOf(face.image);
  const cv::Mat truth = greyOf(truth_rgb);
  const double ppm = sim::CameraRenderer::kTexturePixelsPerMetre;
  const int win = kPatch + 2 * kSearch;
  cv::Mat mx(win, win, CV_32F), my(win, win, CV_32F), gt, score;
  for (int i0 = 0; i0 + kPatch <= face.height(); i0 += kPatch) {
    for (int j0 = 0; j0 + kPatch <= face.width(); j0 += kPatch) {
      bool full = true;
      for (int i = i0; i < i0 + kPatch && full; i += 4)
        for (int j = j0; j < j0 + kPatch && full; j += 4) full = face.texturedAt(j, i);
      if (!full) continue;
      // Ground truth at the texture's texel centres around the patch (bilinear).
      for (int y = 0; y < win; ++y) {
        for (int x = 0; x < win; ++x) {
          const double j = j0 - kSearch + x, i = i0 - kSearch + y;
          mx.at<float>(y, x) = float((j + 0.5) * face.metres_per_pixel_u * ppm - 0.5);
          my.at<float>(y, x) = float((i + 0.5) * face.metres_per_pixel_v * ppm - 0.5);
        }
      }
      cv::remap(truth, gt, mx, my, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
      const cv::Mat patch = tex(cv::Rect(j0, i0, kPatch, kPatch));
      cv::Scalar mean, stddev;
      cv::meanStdDev(gt(cv::Rect(kSearch, kSearch, kPatch, kPatch)), mean, stddev);
      if (stddev[0] < 4.0) continue;  // no texture to place it by
      ++out.tried;
      cv::matchTemplate(gt, patch, score, cv::TM_CCOEFF_NORMED);
      double peak;
      cv::Point at;
      cv::minMaxLoc(score, nullptr, &peak, nullptr, &at);
      if (peak < kMinPeak || at.x == 0 || at.y == 0 || at.x == score.cols - 1 || at.y == score.rows - 1) continue;
      const double dx = at.x - kSearch + parabola(score.at<float>(at.y, at.x - 1), peak, score.at<float>(at.y, at.x + 1));
      const double dy = at.y - kSearch + parabola(score.at<float>(at.y - 1, at.x), peak, score.at<float>(at.y + 1, at.x));
      out.displacement.push_back(std::hypot(dx, dy));
      out.dx.push_back(dx);
      out.dy.push_back(dy);
    }
  }
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[size_t(q * double(v.size() - 1))];
}

/// The drive's images, rendered once per world (at the true poses).
struct Drive {
  std::vector<SegmentRef> refs;
  modeling::FloorPlan plan;
  std::vector<geometry::Pose2> poses;
  std::vector<texturing::PosedFrame> frames;
};

Drive renderDrive(const sim::World& world, double step) {
  Drive d;
  d.plan = truePlan(world, d.refs);
  const sim::StaticScene scene(world);
  sim::CameraRenderer renderer(world, scene, sim::CameraModel{});
  d.poses = drivePoses(d.plan, scene, step);
  for (size_t k = 0; k < d.poses.size(); ++k) {
    texturing::PosedFrame f;
    f.frame.timestamp = 0.2 * double(k);
    f.frame.T_base_camera = renderer.baseToCamera();
    f.frame.image = renderer.render(d.poses[k], {});
    f.T_map_base = d.poses[k];
    d.frames.push_back(std::move(f));
  }
  return d;
}

/// Where the face's end should land on the face (m along it) in an image taken at `truth` and
/// textured at `believed`: the end's true pixel (at the camera's height) cast back through the
/// believed pose onto the wall's plane. The corner lines measure exactly this from the image.
double expectedCornerU(const modeling::Wall& wall, int end, const sensors::CameraFrame& frame,
                       const geometry::Pose2& truth, const geometry::Pose2& believed) {
  const Eigen::Isometry3d T_true = geometry::liftToPose3(truth) * frame.T_base_camera;
  const Eigen::Isometry3d T_bel = geometry::liftToPose3(believed) * frame.T_base_camera;
  const Eigen::Vector2d e = end == 0 ? wall.a : wall.b;
  const Eigen::Vector3d P(e.x(), e.y(), T_true.translation().z());
  const Eigen::Vector3d ray_camera = T_true.inverse() * P;  // the pixel's ray, in the camera frame
  const Eigen::Vector3d ray = T_bel.linear() * ray_camera, c = T_bel.translation();
  const Eigen::Vector2d d = wall.direction(), n(-d.y(), d.x());
  const double t = n.dot(wall.a - c.head<2>()) / n.dot(ray.head<2>());
  return (c.head<2>() + t * ray.head<2>() - wall.a).dot(d);
}

/// Per face (wall id, side), per way of placing its images: the median true placement error
/// (px), and the way the default chose.
struct FaceKey {
  int wall = 0;
  texturing::FaceSide side = texturing::FaceSide::Left;
  bool operator<(const FaceKey& o) const { return wall != o.wall ? wall < o.wall : side < o.side; }
};
struct FaceScores {
  std::map<FaceKey, std::map<std::string, double>> median;  // by the method's own name
  std::map<FaceKey, std::string> chosen;
};

texturing::TexturingOptions optionsFor(const std::string& method) {
  texturing::TexturingOptions o;
  o.align_images = method == "aligned" || method == "best";
  o.mosaic_images = method == "mosaic" || method == "best";
  o.choose_by_misregistration = method == "best";
  return o;
}

/// How often the default's choice was the way with the smallest true error on the face.
void judgeChoice(const FaceScores& scores) {
  int faces = 0, right = 0;
  std::vector<double> regret, chosen_error, oracle_error;
  for (const auto& [key, chosen] : scores.chosen) {
    const auto it = scores.median.find(key);
    if (it == scores.median.end()) continue;
    const auto& by = it->second;
    const auto c = by.find(chosen);
    if (c == by.end() || !std::isfinite(c->second)) continue;
    double best = c->second;
    for (const auto& [m, e] : by)
      if (std::isfinite(e)) best = std::min(best, e);
    ++faces;
    right += c->second <= best + 1e-9;
    regret.push_back(c->second - best);
    chosen_error.push_back(c->second);
    oracle_error.push_back(best);
  }
  std::sort(regret.begin(), regret.end());
  std::printf("          choice: the least true error of the three on %d of %d faces; cost where not: median %.2f px, max %.2f px; "
              "median face error %.2f px (chosen) vs %.2f px (the best of the three on each face)\n",
              right, faces, median(std::vector<double>(regret.begin() + right, regret.end())),
              regret.empty() ? 0.0 : regret.back(), median(chosen_error), median(oracle_error));
}

std::string methodOfFace(const std::string& method) {
  return method == "aligned" ? "direct+aligned" : method;
}

void run(const std::string& name, const std::string& pose_source, const std::string& method, const sim::World& world,
         Drive& drive, double step, const std::string& out_dir, bool per_face, const ErrorParts& parts,
         FaceScores& scores) {
  const auto& refs = drive.refs;
  const auto& plan = drive.plan;
  const bool measured = pose_source == "SLAM, live" || pose_source == "SLAM, offline";
  std::vector<ErrorSample> trace;
  if (measured) {
    const std::string path = std::string(CICERONE_SOURCE_DIR) + "/tests/bench/data/museum_tour_" +
                             (pose_source == "SLAM, live" ? "live" : "offline") + "_slam_error.csv";
    trace = readErrorTrace(path);
    if (trace.size() < 2) {
      std::fprintf(stderr, "bench_wall_texture: no error trace in %s\n", path.c_str());
      std::exit(1);
    }
  }
  const auto used = pose_source == "ground truth" ? drive.poses
                    : measured                    ? withMeasuredError(drive.poses, step, trace, parts)
                                                  : withSlamError(drive.poses, step, 0.043, 0.0035, 2.0, 7);
  auto& frames = drive.frames;
  for (size_t k = 0; k < frames.size(); ++k) frames[k].T_map_base = used[k];
  const texturing::TexturingOptions options = optionsFor(method);
  const auto t0 = std::chrono::steady_clock::now();
  const auto faces = texturing::texturePlan(plan, frames, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  double seen = 0.0, textured = 0.0, min_cov = 1.0, quality = 0.0;
  int quality_faces = 0, moved_faces = 0;
  std::map<std::string, int> by_method;
  Placement placement;
  std::vector<double> relative;
  for (const auto& f : faces) {
    seen += f.seen_area;
    textured += f.textured_area;
    if (f.seen_area > 0.5) min_cov = std::min(min_cov, f.coverage);
    if (f.quality_pairs > 0) quality += f.quality, ++quality_faces;
    moved_faces += f.method != "direct";
    ++by_method[f.method];
    const SegmentRef& r = refs[size_t(f.wall_id - 1)];
    Placement face_placement;
    placePatches(f, sim::renderWallSegmentTexture(world, world.walls[size_t(r.wall)], r.segment,
                                                  sim::CameraRenderer::kTexturePixelsPerMetre),
                 face_placement);
    const FaceKey key{f.wall_id, f.side};
    const double face_median = percentile(face_placement.displacement, 0.5);
    if (method == "best") scores.chosen[key] = f.method;
    else scores.median[key][methodOfFace(method)] = face_median;
    if (per_face) {
      std::printf("  wall %2d %-5s %-14s %4zu images %5d pairs  coverage %6.2f %%  NCC %6.3f  patches %4zu/%-4d median %6.2f  p95 %6.2f",
                  f.wall_id, texturing::faceSideName(f.side), f.method.c_str(), f.frames.size(), f.aligned_pairs,
                  100.0 * f.coverage, f.quality,
                  face_placement.displacement.size(), face_placement.tried, face_median,
                  percentile(face_placement.displacement, 0.95));
      for (const auto& c : f.candidates)
        std::printf("  %s %.1f mm %.1f cm %.2f", c.method.c_str(), 1e3 * c.misregistration, 1e2 * c.departure, c.score);
      if (f.mosaic.pairs > 0)
        std::printf("  chain %d: harris %d, invariant %d, textureless %d (median rule %d), failed %d", f.mosaic.pairs,
                    f.mosaic.harris, f.mosaic.invariant, f.mosaic.textureless, f.mosaic.median_rule, f.mosaic.failed);
      std::printf("\n");
    }
    const auto face_relative = relativeToFace(face_placement);
    relative.insert(relative.end(), face_relative.begin(), face_relative.end());
    placement.tried += face_placement.tried;
    placement.displacement.insert(placement.displacement.end(), face_placement.displacement.begin(),
                                  face_placement.displacement.end());
  }
  // The corner lines found in the images against where the pose error put the face's ends.
  std::vector<double> corner_offset, corner_error;
  int sightings = 0;
  for (const auto& f : faces) {
    sightings += f.corner_sightings;
    const modeling::Wall* wall = plan.findWall(f.wall_id);
    for (const auto& c : f.corner_lines) {
      corner_offset.push_back(std::abs(c.u - f.endU(c.end)));
      const double expected = expectedCornerU(*wall, c.end, frames[size_t(c.frame)].frame, drive.poses[size_t(c.frame)],
                                              used[size_t(c.frame)]);
      corner_error.push_back(std::abs(c.u - expected));
    }
  }
  const auto& d = placement.displacement;
  const double within2 = d.empty() ? 0.0 : double(std::count_if(d.begin(), d.end(), [](double x) { return x <= 2.0; })) / double(d.size());
  std::printf("%-9s %-13s %-8s %6zu %5zu %7d %8.1f %8.1f %7.2f %% %6.1f %% %7.3f %5d/%-5d %7.2f %7.2f %6.0f %% %7.1f %7.2f %7.2f\n",
              name.c_str(), pose_source.c_str(), method.c_str(), frames.size(), faces.size(),
              moved_faces, seen, textured,
              seen > 0 ? 100.0 * textured / seen : 0.0, 100.0 * min_cov, quality_faces ? quality / quality_faces : 0.0,
              int(d.size()), placement.tried, percentile(d, 0.5), percentile(d, 0.95), 100.0 * within2, seconds,
              percentile(relative, 0.5), percentile(relative, 0.95));
  std::printf("          corner lines: %zu in %d sightings; |offset from the plan's end| median %.1f mm, p95 %.1f mm; "
              "|line - where the pose error put the end| median %.1f mm, p95 %.1f mm\n",
              corner_offset.size(), sightings, 1e3 * percentile(corner_offset, 0.5), 1e3 * percentile(corner_offset, 0.95),
              1e3 * percentile(corner_error, 0.5), 1e3 * percentile(corner_error, 0.95));
  if (method == "best") {
    std::printf("          methods kept:");
    for (const auto& [m, count] : by_method) std::printf(" %s %d", m.c_str(), count);
    std::printf("\n");
  }
  std::fflush(stdout);
  if (!out_dir.empty()) {
    const std::string dir =
        out_dir + "/" + name + (pose_source == "ground truth"   ? "_gt"
                          : pose_source == "SLAM, live" ? "_live"
                          : pose_source == "SLAM, offline" ? "_offline"
                                                           : "_synthetic") + "_" + method;
    if (auto s = texturing::writeTextureSet(dir, faces, plan); !s) std::fprintf(stderr, "%s\n", s.error().message.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir, only, poses = "all", method = "all";
  double step = 0.08;
  bool per_face = false;
  ErrorParts parts;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--faces")) per_face = true;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--out")) out_dir = argv[i + 1];
    if (!std::strcmp(argv[i], "--step")) step = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--world")) only = argv[i + 1];
    if (!std::strcmp(argv[i], "--poses")) poses = argv[i + 1];  // gt | tour | synthetic | all
    if (!std::strcmp(argv[i], "--method")) method = argv[i + 1];  // direct | aligned | mosaic | best | all
    if (!std::strcmp(argv[i], "--error-parts")) {
      const std::string list = argv[i + 1];
      parts = {list.find("along") != std::string::npos, list.find("across") != std::string::npos,
               list.find("heading") != std::string::npos};
    }
  }
  std::printf("Wall texturing, 2 mm/px, images every %.2f m; placement in texture px (2 mm)\n", step);
  std::printf("%-9s %-13s %-8s %6s %5s %7s %8s %8s %9s %8s %7s %11s %7s %7s %8s %7s %7s %7s\n", "world", "poses", "method",
              "images", "faces", "moved", "seen m2", "tex m2", "coverage", "min face", "NCC", "patches", "median", "p95", "<= 2 px", "time s", "rel med", "rel p95");
  for (const std::string name : {"museum", "corridor"}) {
    if (!only.empty() && only != name) continue;
    auto world = sim::loadWorld(std::string(CICERONE_SOURCE_DIR) + "/resources/worlds/" + name + ".json");
    if (!world.ok()) {
      std::fprintf(stderr, "%s\n", world.error().message.c_str());
      return 1;
    }
    Drive drive = renderDrive(*world, step);
    for (const std::string source : {"ground truth", "SLAM, live", "SLAM, offline", "synthetic"}) {
      const std::string key = source == "ground truth"    ? "gt"
                              : source == "SLAM, live"    ? "live"
                              : source == "SLAM, offline" ? "offline"
                                                          : "synthetic";
      if (poses != "all" && poses != key) continue;
      FaceScores scores;
      for (const std::string m : {"direct", "aligned", "mosaic", "best"})
        if (method == "all" || method == m) run(name, source, m, *world, drive, step, out_dir, per_face, parts, scores);
      if (method == "all") judgeChoice(scores);
    }
  }
  return 0;
}
