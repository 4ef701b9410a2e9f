#include "core/texturing/mosaic_alignment.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <optional>
#include <tuple>

#include "core/imaging/gray_from_rgb.h"
#include "core/imaging/sequence_registration.h"

namespace cicerone::texturing {
namespace {

constexpr double kMinOverlap = 0.1;   // m² two images must share on the face to be registered
constexpr double kMinOverlapShare = 0.3;  // and this share of the smaller one's rectangle
constexpr size_t kGaps[] = {1, 4, 16};
constexpr double kSampleStep = 0.25;  // m between the points where a pair's homography is read
constexpr double kMinSigmaPx = 0.5;   // a registered pair's error, at least (px in the image)
/// A homography fixes about four points' worth: the samples of one pair share its error, so
/// their sigma grows with the square root of how many more there are.
constexpr double kPointsPerHomography = 4.0;
constexpr double kReject = 0.006;  // m: a sample this far from the others' solution is an outlier
constexpr int kRounds = 2;         // solves, each linearised where the last one put the views
constexpr double kMinPredictedShiftPx = 5.0;  // a pair that hardly moves says nothing of the travel
constexpr double kMedianRuleSigmaPx = 2.0;    // a plain pair aligned by the median rule

std::optional<Eigen::Vector2d> project(const Eigen::Matrix3d& H, const Eigen::Vector2d& p) {
  const Eigen::Vector3d h = H * p.homogeneous();
  if (!(std::abs(h.z()) > 1e-12)) return std::nullopt;
  const Eigen::Vector2d out = h.hnormalized();
  if (!out.allFinite()) return std::nullopt;
  return out;
}

bool inImage(const MapCamera& c, const Eigen::Vector2d& p) {
  return p.x() >= 0.0 && p.y() >= 0.0 && p.x() <= c.width - 1.0 && p.y() <= c.height - 1.0;
}

cv::Rect rectOf(const FaceView& v) { return {v.j0, v.i0, v.j1 - v.j0, v.i1 - v.i0}; }

/// The pairs to register: each view with the next, the 4th and the 16th after it in time, when
/// they share enough of the face. The longer baselines keep the chain from drifting (a pair's
/// error of half a pixel, 1.5 mm on the wall, adds up to centimetres over two hundred steps) and
/// let an inconsistent pair be found and rejected.
std::vector<std::tuple<int, int, size_t>> pairsInTime(const std::vector<FaceView>& views, const WallFace& face) {
  std::vector<int> order(views.size());
  for (size_t k = 0; k < views.size(); ++k) order[k] = int(k);
  std::sort(order.begin(), order.end(), [&](int p, int q) { return views[size_t(p)].frame < views[size_t(q)].frame; });
  const double min_texels = kMinOverlap / (face.su * face.sv);
  std::vector<std::tuple<int, int, size_t>> pairs;
  for (size_t p = 0; p < order.size(); ++p)
    for (const size_t gap : kGaps) {
      if (p + gap >= order.size()) break;
      const cv::Rect ra = rectOf(views[size_t(order[p])]), rb = rectOf(views[size_t(order[p + gap])]);
      const double shared = (ra & rb).area();
      if (shared >= min_texels && shared >= kMinOverlapShare * std::min(ra.area(), rb.area()))
        pairs.emplace_back(order[p], order[p + gap], gap);
    }
  return pairs;
}

/// The poses' prediction of the pair's translation (px): where b sees the wall point at a's
/// image centre, minus that centre.
Eigen::Vector2d predictedShift(const FaceView& a, const FaceView& b) {
  const Eigen::Vector2d centre(0.5 * (a.camera.width - 1), 0.5 * (a.camera.height - 1));
  const auto texel = project(a.H.inverse(), centre);
  const auto in_b = texel ? project(b.H, *texel) : std::nullopt;
  return in_b ? Eigen::Vector2d(*in_b - centre) : Eigen::Vector2d::Zero();
}

/// Where the pair's homography and the views' placements disagree: at points across their
/// overlap, the wall point that `a` shows at texel t is where b shows it (t_b); b's content
/// must move by t - t_b relative to a's.
struct Sample {
  Eigen::Vector2d q, shift;  ///< m on the face: the point (half way) and the disagreement
  double metres_per_px = 0.0;
};

std::vector<Sample> pairSamples(const RegisteredPair& p, const std::vector<FaceView>& placed, const WallFace& face,
                                const TexturingOptions& options) {
  std::vector<Sample> samples;
  const FaceView &A = placed[size_t(p.a)], &B = placed[size_t(p.b)];
  const cv::Rect r = rectOf(A) & rectOf(B);
  if (r.area() == 0) return samples;
  const Eigen::Matrix3d B_inverse = B.H.inverse();
  const double step = kSampleStep / face.su;
  const Eigen::Vector2d texel(face.su, face.sv);
  for (double i = r.y + 0.5 * std::fmod(r.height, step); i < r.y + r.height; i += step)
    for (double j = r.x + 0.5 * std::fmod(r.width, step); j < r.x + r.width; j += step) {
      bool seen = false;
      if (viewWeight(A, face, int(j), int(i), options.min_cos, seen) <= 0.0) continue;
      const Eigen::Vector2d t(j, i);
      const auto pa = project(A.H, t);
      if (!pa || !inImage(A.camera, *pa)) continue;
      const auto pb = project(p.H, *pa);
      if (!pb || !inImage(B.camera, *pb)) continue;
      const auto tb = project(B_inverse, *pb);
      const auto tb_next = project(B_inverse, *pb + Eigen::Vector2d(1.0, 0.0));
      if (!tb || !tb_next || !rectOf(B).contains(cv::Point(int(tb->x()), int(tb->y())))) continue;
      if (viewWeight(B, face, int(tb->x()), int(tb->y()), options.min_cos, seen) <= 0.0) continue;
      samples.push_back({(0.5 * (t + *tb) + Eigen::Vector2d::Constant(0.5)).cwiseProduct(texel),
                         (t - *tb).cwiseProduct(texel), (*tb_next - *tb).norm() * face.su});
    }
  return samples;
}

void pairMeasurements(const RegisteredPair& p, const std::vector<FaceView>& moved, const WallFace& face,
                      const TexturingOptions& options, std::vector<CorrectionMeasurement>& out) {
  const auto samples = pairSamples(p, moved, face, options);
  const double spread = std::sqrt(std::max(1.0, double(samples.size()) / kPointsPerHomography));
  for (const Sample& s : samples) {
    CorrectionMeasurement m;
    m.a = p.a;
    m.b = p.b;
    m.Ja = contentMotionJacobian(moved[size_t(p.a)], face, s.q);
    m.Jb = contentMotionJacobian(moved[size_t(p.b)], face, s.q);
    m.value = s.shift;
    m.sigma = std::max(kMinSigmaPx, p.sigma_px) * s.metres_per_px * spread;
    out.push_back(m);
  }
}


/// Paper §4.2's rule for textureless walls: a plain pair's translation is the median, over the
/// registered neighbours, of the measured translation per predicted one (the robot's travel as
/// the poses know it, turns included), times its own prediction. Fewer than three registered
/// neighbours: nothing to take a median of, and the plain images keep their poses' place.
void alignPlainPairsByMedian(const std::vector<std::tuple<int, int, Eigen::Vector2d>>& plain,
                             const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& measured_predicted,
                             FaceRegistration& out) {
  std::vector<double> ratios;
  for (const auto& [measured, predicted] : measured_predicted)
    if (std::abs(predicted.x()) > kMinPredictedShiftPx) ratios.push_back(measured.x() / predicted.x());
  if (ratios.size() < 3) return;
  const auto mid = ratios.begin() + std::ptrdiff_t(ratios.size() / 2);
  std::nth_element(ratios.begin(), mid, ratios.end());
  const double ratio = *mid;
  for (const auto& [a, b, predicted] : plain) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
    H.block<2, 1>(0, 2) = ratio * predicted;
    out.pairs.push_back({a, b, H, kMedianRuleSigmaPx});
    ++out.chain.median_rule;
  }
}

}  // namespace

FaceRegistration registerFaceImages(const WallFace& face, const std::vector<FaceView>& views,
                                    const std::vector<PosedFrame>& frames) {
  FaceRegistration out;
  if (views.size() < 2) return out;
  std::vector<imaging::GrayImage> images;
  for (const FaceView& v : views) images.push_back(imaging::grayFromRgb(*frames[size_t(v.frame)].frame.image));
  std::vector<std::tuple<int, int, Eigen::Vector2d>> plain;  // neighbours too plain to register
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> measured_predicted;  // registered neighbours
  // Neighbours with every method; longer baselines with Harris + NCC only (the invariant
  // methods cost ten times as much, and a pair they alone register adds little to a chain that
  // its neighbours already hold).
  for (const bool neighbours : {true, false}) {
    imaging::SequenceOptions sequence;
    sequence.threads = 1;  // the faces are textured in parallel already
    if (!neighbours) sequence.fallbacks.clear();
    std::vector<std::pair<int, int>> pairs;
    for (const auto& [a, b, gap] : pairsInTime(views, face))
      if ((gap == 1) == neighbours) pairs.emplace_back(a, b);
    std::vector<imaging::PairRequest> requests;
    for (const auto& [a, b] : pairs) requests.push_back({a, b, predictedShift(views[size_t(a)], views[size_t(b)])});
    const auto result = imaging::registerPairs(images, requests, sequence);
    if (!result) continue;  // an empty image: nothing to register
    for (size_t r = 0; r < pairs.size(); ++r) {
      const imaging::SequencePair& pair = (*result)[r];
      const bool registered =
          pair.source == imaging::PairSource::kHarrisNcc || pair.source == imaging::PairSource::kFallback;
      ++out.chain.pairs;
      if (pair.source == imaging::PairSource::kHarrisNcc) ++out.chain.harris;
      else if (pair.source == imaging::PairSource::kFallback) ++out.chain.invariant;
      else ++(pair.textureless ? out.chain.textureless : out.chain.failed);
      if (registered) {
        out.pairs.push_back({pairs[r].first, pairs[r].second, pair.registration.H, pair.registration.rmsError});
        if (neighbours) measured_predicted.emplace_back(pair.registration.translation, *requests[r].prior);
      } else if (neighbours && pair.textureless) {
        plain.emplace_back(pairs[r].first, pairs[r].second, *requests[r].prior);
      }
    }
  }
  alignPlainPairsByMedian(plain, measured_predicted, out);
  return out;
}

ViewAlignment mosaicViews(const WallFace& face, const std::vector<FaceView>& views, const TexturingOptions& options,
                          const std::vector<CornerLine>& anchors, const FaceRegistration& registration) {
  const size_t n = views.size();
  ViewAlignment out;
  out.corrections.assign(n, ViewCorrection{});
  out.offsets.assign(n, Eigen::Vector2d::Zero());
  if (n < 2 || (registration.pairs.empty() && anchors.size() < 2)) return out;
  std::vector<ViewCorrection> so_far(n);
  std::vector<FaceView> moved = views;
  std::vector<CorrectionMeasurement> solved;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<CorrectionMeasurement> measured;
    for (const auto& p : registration.pairs) pairMeasurements(p, moved, face, options, measured);
    auto [solution, kept] = solvePlacement(std::move(measured), face, views, moved, so_far, anchors, kReject);
    keepBelievable(solution);
    so_far = solution;
    solved = std::move(kept);
    moved = views;
    for (size_t k = 0; k < n; ++k) correctView(moved[k], face, so_far[k]);
  }
  return summarisePlacement(face, views, so_far, solved, int(registration.pairs.size()));
}

std::vector<double> featureResiduals(const WallFace& face, const std::vector<FaceView>& placed,
                                     const TexturingOptions& options, const FaceRegistration& registration) {
  std::vector<double> out;
  for (const auto& p : registration.pairs)
    for (const Sample& s : pairSamples(p, placed, face, options)) out.push_back(s.shift.norm());
  return out;
}

}  // namespace cicerone::texturing
