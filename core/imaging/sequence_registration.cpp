#include "core/imaging/sequence_registration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "core/imaging/harris_ncc_matcher.h"
#include "core/imaging/homography_fit.h"
#include "core/imaging/parallel.h"

namespace cicerone::imaging {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Runs job(first, last) on contiguous chunks, one per thread: within a chunk the pairs go in
// order, so each can take the previous pair's translation as its prior.
void parallelChunks(int count, int threads, const std::function<void(int, int)>& job) {
  const int chunks = std::max(1, std::min(threads, count));
  std::vector<std::thread> pool;
  for (int c = 1; c < chunks; ++c)
    pool.emplace_back(job, c * count / chunks, (c + 1) * count / chunks);
  job(0, count / chunks);
  for (auto& thread : pool) thread.join();
}

Eigen::Vector2d centreShift(const Eigen::Matrix3d& H, const GrayImage& image) {
  const Eigen::Vector2d centre((image.width - 1) / 2.0, (image.height - 1) / 2.0);
  return applyHomography(H, centre) - centre;
}

Eigen::Matrix3d shiftHomography(const Eigen::Vector2d& t) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  H.block<2, 1>(0, 2) = t;
  return H;
}

struct PairInput {
  const GrayImage& from;
  const GrayImage& to;
  const HarrisCorners& cornersFrom;
  const HarrisCorners& cornersTo;
  std::optional<Eigen::Vector2d> prior;
  bool priorFromOdometry = false;
};

RegistrationAttempt harrisAttempt(const PairInput& in, const SequenceOptions& o, bool windowed) {
  const auto start = Clock::now();
  HarrisNccOptions harris = o.registration.harris;
  if (windowed && in.prior) {
    harris.translationGuess = *in.prior;
    harris.searchRadius = o.searchRadius;
  }
  RegistrationAttempt a = judgeMatches(RegistrationMethod::kHarrisNcc,
                                       matchHarrisCorners(in.cornersFrom, in.cornersTo, harris),
                                       in.from, in.to, o.registration);
  a.seconds = since(start);
  return a;
}

SequencePair registerOne(const PairInput& in, const SequenceOptions& o) {
  const auto start = Clock::now();
  SequencePair pair;
  pair.prior = in.prior;
  const RegistrationMethod method = o.registration.method;
  std::vector<RegistrationAttempt> attempts;
  pair.textureless = in.cornersFrom.meanGradient < o.minMeanGradient ||
                     in.cornersTo.meanGradient < o.minMeanGradient;
  // The best trustworthy attempt by inlier quality; the search stops at the first good one.
  std::optional<std::size_t> best;
  const auto consider = [&] {
    const RegistrationAttempt& a = attempts.back();
    if (a.trustworthy && (!best || a.quality() > attempts[*best].quality()))
      best = attempts.size() - 1;
  };
  const auto good = [&] {
    if (!best) return false;
    const RegistrationAttempt& a = attempts[*best];
    return method == RegistrationMethod::kHarrisNcc ||
           (a.inliers >= o.acceptInliers && a.rmsError <= o.acceptRms);
  };
  if (!pair.textureless) {
    if (method == RegistrationMethod::kAuto || method == RegistrationMethod::kHarrisNcc) {
      attempts.push_back(harrisAttempt(in, o, true));
      consider();
      // A prior guessed from the previous pair may be wrong: once more over the whole image.
      if (!good() && in.prior && !in.priorFromOdometry) {
        attempts.push_back(harrisAttempt(in, o, false));
        consider();
      }
    }
    std::vector<RegistrationMethod> others;
    if (method == RegistrationMethod::kAuto)
      others = o.fallbacks;
    else if (method != RegistrationMethod::kHarrisNcc)
      others = {method};
    for (const RegistrationMethod m : others) {
      if (good()) break;
      attempts.push_back(attemptMethod(m, in.from, in.to, o.registration));
      RegistrationAttempt& a = attempts.back();
      if (a.trustworthy && in.prior && in.priorFromOdometry &&
          (centreShift(a.H, in.from) - *in.prior).norm() > o.priorTolerance) {
        a.trustworthy = false;
        a.reason = "disagrees with the odometry prior";
      }
      consider();
    }
  }
  const RegistrationAttempt* accepted = best ? &attempts[*best] : nullptr;
  if (accepted) {
    pair.registration = finishRegistration(*accepted, in.from, in.to, o.registration);
    // The refit is for poorly localised keypoints; an already exact fit (Harris on a narrow
    // textured strip) it can only tilt, so it is kept only if it lowers the RMS error.
    if (pair.registration.guided && pair.registration.rmsError > accepted->rmsError) {
      RegistrationOptions unrefined = o.registration;
      unrefined.guided.enabled = false;
      pair.registration = finishRegistration(*accepted, in.from, in.to, unrefined);
    }
    pair.source = accepted->method == RegistrationMethod::kHarrisNcc ? PairSource::kHarrisNcc
                                                                     : PairSource::kFallback;
  } else {
    RegistrationAttempt none;
    none.reason = pair.textureless ? "textureless" : "no method trusted";
    for (const auto& a : attempts)
      if (a.inliers > none.inliers) none = a, none.trustworthy = false;
    static_cast<RegistrationAttempt&>(pair.registration) = none;
    pair.registration.translation = centreShift(none.H, in.from);
  }
  pair.registration.attempts = std::move(attempts);
  pair.registration.totalSeconds = since(start);
  return pair;
}

double median(std::vector<double> values) {
  const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values.begin(), mid));
}

std::optional<Eigen::Vector2d> medianOf(const std::vector<Eigen::Vector2d>& v) {
  if (v.empty()) return std::nullopt;
  std::vector<double> x, y;
  for (const auto& p : v) x.push_back(p.x()), y.push_back(p.y());
  return Eigen::Vector2d(median(x), median(y));
}

// Paper §4.2: the textureless pairs aligned by the median translation per metre of the pairs
// that were registered, times their own travel (or the median translation without travel).
void alignByMedian(SequenceRegistration& seq, const SequenceMotion& motion, bool onlyTextureless) {
  const bool haveTravel = !motion.travel.empty();
  std::vector<Eigen::Vector2d> ratios, shifts;
  for (std::size_t i = 0; i < seq.pairs.size(); ++i) {
    const SequencePair& p = seq.pairs[i];
    if (p.source != PairSource::kHarrisNcc && p.source != PairSource::kFallback) continue;
    shifts.push_back(p.registration.translation);
    if (haveTravel && std::abs(motion.travel[i]) > 1e-6)
      ratios.push_back(p.registration.translation / motion.travel[i]);
  }
  seq.medianPixelsPerMetre = medianOf(ratios);
  seq.medianTranslation = medianOf(shifts);
  // Nothing registered to learn from: the odometry prior's own scale, if given.
  const std::optional<Eigen::Vector2d> perMetre =
      seq.medianPixelsPerMetre ? seq.medianPixelsPerMetre : motion.pixelsPerMetre;
  for (std::size_t i = 0; i < seq.pairs.size(); ++i) {
    SequencePair& p = seq.pairs[i];
    if (p.source != PairSource::kFailed || (onlyTextureless && !p.textureless)) continue;
    std::optional<Eigen::Vector2d> shift;
    if (haveTravel && perMetre)
      shift = *perMetre * motion.travel[i];
    else if (!haveTravel)
      shift = seq.medianTranslation;
    if (!shift) continue;
    p.registration.H = shiftHomography(*shift);
    p.registration.translation = *shift;
    p.registration.matches = p.registration.inliers = 0;
    p.registration.rmsError = 0.0;
    p.registration.reason.clear();
    p.source = PairSource::kMedianOfTravel;
    seq.alignedByMedian.push_back(int(i));
  }
}

}  // namespace

std::vector<Eigen::Matrix3d> SequenceRegistration::homographies() const {
  std::vector<Eigen::Matrix3d> H;
  for (const auto& p : pairs) H.push_back(p.registration.H);
  return H;
}

int SequenceRegistration::count(PairSource source) const {
  return int(std::count_if(pairs.begin(), pairs.end(),
                           [&](const SequencePair& p) { return p.source == source; }));
}

Result<SequenceRegistration> registerSequence(const std::vector<GrayImage>& images,
                                              const SequenceMotion& motion,
                                              const SequenceOptions& options) {
  if (images.size() < 2)
    return Error{"a sequence needs at least two images (got " + std::to_string(images.size()) +
                 ")"};
  for (std::size_t i = 0; i < images.size(); ++i)
    if (images[i].empty()) return Error{"image " + std::to_string(i + 1) + " is empty"};
  const int pairCount = int(images.size()) - 1;
  if (!motion.travel.empty() && int(motion.travel.size()) != pairCount)
    return Error{std::to_string(images.size()) + " images need " + std::to_string(pairCount) +
                 " travel values, got " + std::to_string(motion.travel.size())};
  if (!motion.priors.empty() && int(motion.priors.size()) != pairCount)
    return Error{std::to_string(images.size()) + " images need " + std::to_string(pairCount) +
                 " prior translations, got " + std::to_string(motion.priors.size())};
  const auto start = Clock::now();
  const int threads = std::max(1, options.threads);
  const OpenCvThreadsOff openCvOff(threads > 1);

  SequenceRegistration seq;
  std::vector<HarrisCorners> corners(images.size());
  parallelFor(int(images.size()), threads, [&](int k) {
    corners[std::size_t(k)] =
        detectHarrisCorners(images[std::size_t(k)], options.registration.harris);
  });
  seq.detectSeconds = since(start);

  seq.pairs.resize(std::size_t(pairCount));
  const auto input = [&](int i, std::optional<Eigen::Vector2d> prior, bool odometry) {
    const auto k = std::size_t(i);
    return PairInput{images[k], images[k + 1], corners[k], corners[k + 1], prior, odometry};
  };
  if (!motion.priors.empty() || (motion.pixelsPerMetre && !motion.travel.empty())) {
    parallelFor(pairCount, threads, [&](int i) {
      const Eigen::Vector2d prior = !motion.priors.empty()
                                        ? motion.priors[std::size_t(i)]
                                        : Eigen::Vector2d(*motion.pixelsPerMetre * motion.travel[std::size_t(i)]);
      seq.pairs[std::size_t(i)] = registerOne(input(i, prior, true), options);
    });
  } else {
    parallelChunks(pairCount, threads, [&](int first, int last) {
      std::optional<Eigen::Vector2d> prior;
      for (int i = first; i < last; ++i) {
        SequencePair& p = seq.pairs[std::size_t(i)];
        p = registerOne(input(i, prior, false), options);
        if (p.source != PairSource::kFailed) prior = p.registration.translation;
      }
    });
  }
  if (options.alignTexturelessByMedian)
    alignByMedian(seq, motion, options.medianOnlyForTextureless);
  if (options.translationOnly)
    for (auto& p : seq.pairs)
      if (p.source != PairSource::kFailed)
        p.registration.H = shiftHomography(p.registration.translation);
  seq.seconds = since(start);
  return seq;
}

Result<std::vector<SequencePair>> registerPairs(const std::vector<GrayImage>& images,
                                                const std::vector<PairRequest>& requests,
                                                const SequenceOptions& options) {
  std::vector<bool> used(images.size(), false);
  for (std::size_t r = 0; r < requests.size(); ++r) {
    for (const int k : {requests[r].from, requests[r].to}) {
      if (k < 0 || std::size_t(k) >= images.size())
        return Error{"pair " + std::to_string(r + 1) + ": image " + std::to_string(k + 1) + " of " +
                     std::to_string(images.size()) + " does not exist"};
      if (images[std::size_t(k)].empty())
        return Error{"pair " + std::to_string(r + 1) + ": image " + std::to_string(k + 1) + " is empty"};
      used[std::size_t(k)] = true;
    }
  }
  const int threads = std::max(1, options.threads);
  const OpenCvThreadsOff openCvOff(threads > 1);
  std::vector<HarrisCorners> corners(images.size());
  parallelFor(int(images.size()), threads, [&](int k) {
    if (used[std::size_t(k)])
      corners[std::size_t(k)] = detectHarrisCorners(images[std::size_t(k)], options.registration.harris);
  });
  std::vector<SequencePair> pairs(requests.size());
  parallelFor(int(requests.size()), threads, [&](int r) {
    const PairRequest& q = requests[std::size_t(r)];
    const auto from = std::size_t(q.from), to = std::size_t(q.to);
    pairs[std::size_t(r)] = registerOne(
        PairInput{images[from], images[to], corners[from], corners[to], q.prior, q.prior.has_value()}, options);
  });
  return pairs;
}

}  // namespace cicerone::imaging
