// The corridor experiment of paper §4.2 on the simulator: the robot drives along the 20 x 2 m
// corridor with its side camera (90° right, 1.2 m up, 640x480, 5 Hz) looking at the south wall
// 1 m away; 123 frames are registered by registerSequence with odometry priors and blended into
// one mosaic. Target (#7): 123 images in <= 10 s on two cores. Run by hand:
//   build/default/tests/bench/bench_corridor_mosaic [mosaic.png] [--no-prior] [--threads N]
//       [--method auto|harris|sift|akaze|orb] [--homography] [--pairs] [--min-gradient G]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <variant>
#include <vector>

#include "core/geometry/pose3.h"
#include "core/imaging/corner_projection.h"
#include "core/imaging/gray_from_rgb.h"
#include "core/imaging/harris_ncc_matcher.h"
#include "core/imaging/image_mosaic.h"
#include "core/imaging/sequence_registration.h"
#include "core/sim/simulator.h"

using namespace cicerone;

namespace {

constexpr int kImages = 123;
constexpr double kSpeed = 0.7;  // m/s: 0.14 m (70 px on the wall) between frames

struct Frame {
  imaging::GrayImage gray;
  imaging::RgbPixels rgb;
  double odometryTravel = 0.0;  // odometry's path length so far, m (to the frame's time)
  double trueX = 0.0;           // the true pose
  double trueY = 0.0;
  double fx = 0.0;
  Eigen::Isometry3d T_map_camera = Eigen::Isometry3d::Identity();  // from the true pose
};

// The robot's distance to the wall on its right: the lidar's beams within 2° of -90°.
double rightWallDistance(const sensors::LaserScan& scan) {
  std::vector<double> r;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = scan.angle_min + double(i) * scan.angle_increment;
    if (std::abs(a + M_PI / 2) < 2.0 * M_PI / 180.0 && scan.isValid(i)) r.push_back(scan.ranges[i]);
  }
  if (r.empty()) return 0.0;
  std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(r.size() / 2), r.end());
  return r[r.size() / 2];
}

std::vector<Frame> driveAlongTheCorridor(double& wallDistance, double& simSeconds) {
  auto world = sim::loadWorld(std::string(CICERONE_SOURCE_DIR) + "/resources/worlds/corridor.json");
  if (!world.ok()) {
    std::fprintf(stderr, "%s\n", world.error().message.c_str());
    std::exit(1);
  }
  world->tours.clear();                            // no curator walking ahead of the robot
  world->curator_start = Eigen::Vector2d(-30, 0);  // she stands outside the corridor
  sim::SimulatorOptions options;
  options.visitors = false;
  sim::Simulator simulator(world.value(), options);
  simulator.setCommand({0.0, kSpeed, 0.0});
  std::vector<Frame> frames;
  std::vector<sensors::Message> out;
  sensors::Odometry odometry;
  double travelled = 0.0;  // path length of the odometry poses: its heading drifts, its steps not
  bool haveOdometry = false;
  wallDistance = 0.0;
  while (int(frames.size()) < kImages && simulator.time() < 60.0) {
    simulator.step(out);
    for (const auto& m : out) {
      if (const auto* o = std::get_if<sensors::Odometry>(&m)) {
        if (haveOdometry) travelled += (o->pose.translation() - odometry.pose.translation()).norm();
        odometry = *o;
        haveOdometry = true;
      } else if (const auto* s = std::get_if<sensors::LaserScan>(&m)) {
        if (wallDistance == 0.0) wallDistance = rightWallDistance(*s);
      } else if (const auto* f = std::get_if<sensors::CameraFrame>(&m)) {
        if (!f->image || !haveOdometry) continue;
        Frame frame;
        frame.gray = imaging::grayFromRgb(*f->image);
        frame.rgb = {f->image->width, f->image->height, f->image->pixels};
        frame.odometryTravel =
            travelled + odometry.linear_velocity * (f->timestamp - odometry.timestamp);
        const auto truth = simulator.groundTruth();
        frame.trueX = truth.robot.x();
        frame.trueY = truth.robot.y();
        frame.fx = f->intrinsics.fx;
        frame.T_map_camera = geometry::liftToPose3(truth.robot) * f->T_base_camera;
        frames.push_back(std::move(frame));
      }
    }
    out.clear();
  }
  simSeconds = simulator.time();
  return frames;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

// The corner machinery checked on the corridor: the outer vertical edges of the south wall's
// picture frames (segment 3 runs from x = 20 to x = 0 along y = 0) stand in for plan corners;
// their columns predicted from the true camera poses against the Sobel + Hough lines.
void reportVerticalLines(const std::vector<Frame>& frames) {
  auto world = sim::loadWorld(std::string(CICERONE_SOURCE_DIR) + "/resources/worlds/corridor.json");
  std::vector<Eigen::Vector2d> edges;
  for (const auto& p : world->paintings)
    if (p.segment == 3) {
      edges.emplace_back(20.0 - p.offset, 0.0);
      edges.emplace_back(20.0 - p.offset - p.width, 0.0);
    }
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<imaging::VerticalLine>> lines;
  std::vector<Eigen::Isometry3d> poses;
  std::size_t count = 0;
  for (const Frame& f : frames) {
    lines.push_back(imaging::findVerticalLines(f.gray));
    poses.push_back(f.T_map_camera);
    count += lines.back().size();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const imaging::PinholeColumns camera{frames[0].fx, (frames[0].gray.width - 1) / 2.0,
                                       frames[0].gray.width};
  const auto seen = imaging::sightCorners(poses, camera, edges, lines, 10.0);
  std::vector<double> offsets;
  for (const auto& s : seen)
    if (s.lineColumn) offsets.push_back(std::abs(*s.lineColumn - s.predictedColumn));
  std::printf(
      "vertical lines: %zu in %zu images (%.2f s, one thread); picture-frame edges seen "
      "%zu times, on a detected line (within 10 px) %zu times: |line - predicted| median "
      "%.2f px, max %.2f px\n",
      count, frames.size(), seconds, seen.size(), offsets.size(), percentile(offsets, 0.5),
      percentile(offsets, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
  std::string mosaicPath = "corridor_mosaic.png";
  bool usePrior = true, listPairs = false;
  imaging::SequenceOptions options;
  options.translationOnly = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-prior")
      usePrior = false;
    else if (a == "--threads" && i + 1 < argc)
      options.threads = std::atoi(argv[++i]);
    else if (a == "--min-gradient" && i + 1 < argc)
      options.minMeanGradient = std::atof(argv[++i]);
    else if (a == "--pairs")
      listPairs = true;
    else if (a == "--homography")
      options.translationOnly = false;
    else if (a == "--method" && i + 1 < argc) {
      const auto m = imaging::parseMethod(argv[++i]);
      if (!m) return std::fprintf(stderr, "unknown method %s\n", argv[i]), 2;
      options.registration.method = *m;
    } else
      mosaicPath = a;
  }

  double wallDistance = 0.0, simSeconds = 0.0;
  const auto simStart = std::chrono::steady_clock::now();
  const std::vector<Frame> frames = driveAlongTheCorridor(wallDistance, simSeconds);
  const double simWall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - simStart).count();
  if (frames.size() < 2 || wallDistance <= 0.0) {
    std::fprintf(stderr, "the drive gave %zu frames and wall distance %.2f\n", frames.size(),
                 wallDistance);
    return 1;
  }

  std::vector<imaging::GrayImage> gray;
  std::vector<imaging::RgbPixels> rgb;
  for (const Frame& f : frames) gray.push_back(f.gray), rgb.push_back(f.rgb);
  imaging::SequenceMotion motion;
  for (std::size_t k = 0; k + 1 < frames.size(); ++k)
    motion.travel.push_back(frames[k + 1].odometryTravel - frames[k].odometryTravel);
  // The camera looks right: moving forward, the wall's content moves right in the image.
  if (usePrior) motion.pixelsPerMetre = Eigen::Vector2d(frames[0].fx / wallDistance, 0.0);

  const auto regStart = std::chrono::steady_clock::now();
  const auto seq = imaging::registerSequence(gray, motion, options);
  const double regSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - regStart).count();
  if (!seq) return std::fprintf(stderr, "%s\n", seq.error().message.c_str()), 1;

  const auto mosaicStart = std::chrono::steady_clock::now();
  const auto mosaic = imaging::writeMosaicOf(rgb, seq->homographies(), mosaicPath);
  const double mosaicSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - mosaicStart).count();

  // Per method.
  int byMethod[5] = {0, 0, 0, 0, 0};
  for (const auto& p : seq->pairs)
    if (p.source == imaging::PairSource::kHarrisNcc || p.source == imaging::PairSource::kFallback)
      ++byMethod[int(p.registration.method)];
  // Accuracy: the true shift of pair k is fx (x_{k+1} - x_k) / distance of the camera to the
  // wall (the robot's y: the wall is y = 0, the camera sits above the base's origin).
  std::vector<double> measuredErr, medianErr;
  double chained = 0.0, chainedTrue = 0.0, worstChain = 0.0;
  for (std::size_t k = 0; k < seq->pairs.size(); ++k) {
    const double d = 0.5 * (frames[k].trueY + frames[k + 1].trueY);
    const double truth = frames[k].fx * (frames[k + 1].trueX - frames[k].trueX) / d;
    const auto& p = seq->pairs[k];
    const double err = std::abs(p.registration.translation.x() - truth);
    if (p.source == imaging::PairSource::kMedianOfTravel)
      medianErr.push_back(err);
    else if (p.source != imaging::PairSource::kFailed)
      measuredErr.push_back(err);
    if (listPairs)
      std::printf(
          "pair %3zu-%3zu %-7s %-6s %4d inliers rms %.2f  shift %7.2f true %7.2f  error %5.2f "
          "px  %.2f s %s\n",
          k + 1, k + 2,
          p.source == imaging::PairSource::kMedianOfTravel ? "median"
          : p.source == imaging::PairSource::kFailed       ? "failed"
                                                           : "method",
          std::string(imaging::methodName(p.registration.method)).c_str(), p.registration.inliers,
          p.registration.rmsError, p.registration.translation.x(), truth, err,
          p.registration.totalSeconds, p.textureless ? "textureless" : "");
    chained += p.registration.translation.x();
    chainedTrue += truth;
    worstChain = std::max(worstChain, std::abs(chained - chainedTrue));
  }

  std::printf(
      "Corridor mosaic (#7, paper §4.2): %zu images of %dx%d, robot at %.2f m/s, wall "
      "%.3f m away (lidar), %.1f s simulated in %.1f s\n",
      frames.size(), frames[0].gray.width, frames[0].gray.height, kSpeed, wallDistance, simSeconds,
      simWall);
  std::printf("prior: %s; threads %d; method %s; %s\n",
              usePrior ? "odometry travel x fx / wall distance" : "previous pair's translation",
              options.threads,
              std::string(imaging::methodName(options.registration.method)).c_str(),
              options.translationOnly ? "pairs aligned by translation" : "full homographies");
  std::printf(
      "registration: %.2f s (corner detection %.2f s), mosaic: %.2f s, total: %.2f s "
      "(target 10 s) %s\n",
      regSeconds, seq->detectSeconds, mosaicSeconds, regSeconds + mosaicSeconds,
      regSeconds + mosaicSeconds <= 10.0 ? "ok" : "SLOW");
  std::printf("pairs: %zu; harris %d, orb %d, sift %d, akaze %d, median of travel %d, failed %d\n",
              seq->pairs.size(), byMethod[int(imaging::RegistrationMethod::kHarrisNcc)],
              byMethod[int(imaging::RegistrationMethod::kOrb)],
              byMethod[int(imaging::RegistrationMethod::kSift)],
              byMethod[int(imaging::RegistrationMethod::kAkaze)],
              seq->count(imaging::PairSource::kMedianOfTravel),
              seq->count(imaging::PairSource::kFailed));
  if (seq->medianPixelsPerMetre)
    std::printf("median pixels per metre of travel: %.1f (prior %.1f)\n",
                seq->medianPixelsPerMetre->x(), frames[0].fx / wallDistance);
  std::printf("aligned by the median rule:");
  for (int i : seq->alignedByMedian) std::printf(" %d-%d", i + 1, i + 2);
  std::printf("%s\n", seq->alignedByMedian.empty() ? " none" : "");
  int textureless = 0;
  for (const auto& p : seq->pairs) textureless += p.textureless;
  std::printf("textureless pairs (mean gradient < %.1f): %d\n", options.minMeanGradient,
              textureless);
  std::printf(
      "shift error vs truth, registered pairs (%zu): median %.2f px, 95%% %.2f px, max "
      "%.2f px\n",
      measuredErr.size(), percentile(measuredErr, 0.5), percentile(measuredErr, 0.95),
      percentile(measuredErr, 1.0));
  if (!medianErr.empty())
    std::printf("shift error vs truth, median-rule pairs (%zu): median %.2f px, max %.2f px\n",
                medianErr.size(), percentile(medianErr, 0.5), percentile(medianErr, 1.0));
  std::printf(
      "chained shift: %.1f px measured, %.1f px true; drift at the end %.1f px, worst "
      "%.1f px (%.1f mm on the wall)\n",
      chained, chainedTrue, chained - chainedTrue, worstChain,
      1000.0 * worstChain * wallDistance / frames[0].fx);
  if (listPairs) {
    // The textureless rule's margin: the mean gradients on either side of the threshold.
    double plainMax = 0.0, texturedMin = 1e9;
    for (const auto& g : gray) {
      const double m = imaging::detectHarrisCorners(g).meanGradient;
      if (m < options.minMeanGradient)
        plainMax = std::max(plainMax, m);
      else
        texturedMin = std::min(texturedMin, m);
    }
    std::printf("mean gradient: textureless images up to %.2f, the others from %.2f\n", plainMax,
                texturedMin);
    std::printf("mean gradient per image:");
    for (const auto& g : gray) std::printf(" %.2f", imaging::detectHarrisCorners(g).meanGradient);
    std::printf("\n");
  }
  reportVerticalLines(frames);
  if (!mosaic) return std::fprintf(stderr, "mosaic: %s\n", mosaic.error().message.c_str()), 1;
  std::printf("mosaic: %s, %d x %d px\n", mosaicPath.c_str(), mosaic->width, mosaic->height);
  return 0;
}
