#include "core/imaging/sequence_registration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace cicerone::imaging {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr double kTruePixelsPerMetre = 250.0;  // the wall 2 m away, fx = 500

// A long wall: random grey rectangles with integer edges, except a plain stretch (grey 150,
// ±1 level of noise) from plainFrom to plainTo; crops of it are exact views shifted by known
// whole pixels.
GrayImage longWall(int width, int height, int plainFrom, int plainTo, unsigned seed) {
  std::mt19937 rng(seed);
  GrayImage wall{width, height, std::vector<std::uint8_t>(std::size_t(width) * height, 128)};
  std::uniform_int_distribution<int> ux(-40, width), uy(-40, height), size(6, 50), grey(20, 235);
  for (int i = 0; i < width * height / 300; ++i) {
    const int x0 = ux(rng), y0 = uy(rng), x1 = x0 + size(rng), y1 = y0 + size(rng), g = grey(rng);
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x1); ++x)
        wall.pixels[std::size_t(y) * width + x] = std::uint8_t(g);
  }
  std::uniform_int_distribution<int> noise(-1, 1);
  for (int y = 0; y < height; ++y)
    for (int x = std::max(0, plainFrom); x < std::min(width, plainTo); ++x)
      wall.pixels[std::size_t(y) * width + x] = std::uint8_t(150 + noise(rng));
  return wall;
}

GrayImage crop(const GrayImage& wall, int x0, int y0) {
  GrayImage image{kWidth, kHeight, std::vector<std::uint8_t>(std::size_t(kWidth) * kHeight)};
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      image.pixels[std::size_t(y) * kWidth + x] = wall.at(x0 + x, y0 + y);
  return image;
}

// The robot's walk past the wall: image k is the crop at (x[k], y[k]); what is at u in image
// k is at u - (x[k+1] - x[k]) in image k + 1. Travel is what odometry says, 1 % off at random.
struct Walk {
  std::vector<GrayImage> images;
  std::vector<Eigen::Vector2d> trueShift;  // per pair, to - from
  std::vector<double> travel;              // per pair, m
  std::vector<int> texturelessPairs;       // an image of the pair lies wholly on the plain stretch
  std::vector<int> texturedPairs;          // both images' overlap has >= 100 px of texture
};

Walk walk(int plainFrom, int plainTo) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> step(28, 44), dy(-1, 1);
  std::normal_distribution<double> odometryError(0.0, 0.01);
  std::vector<int> xs{10}, ys{20};
  for (int k = 1; k < 24; ++k) {
    xs.push_back(xs.back() + step(rng));
    ys.push_back(ys.back() + dy(rng));
  }
  const GrayImage wall = longWall(xs.back() + kWidth + 10, kHeight + 60, plainFrom, plainTo, 3);
  Walk w;
  for (std::size_t k = 0; k < xs.size(); ++k) w.images.push_back(crop(wall, xs[k], ys[k]));
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double step = xs[k + 1] - xs[k];
    w.trueShift.emplace_back(-step, -(ys[k + 1] - ys[k]));
    w.travel.push_back(step / kTruePixelsPerMetre * (1.0 + odometryError(rng)));
    const auto plain = [&](std::size_t i) {
      return xs[i] >= plainFrom && xs[i] + kWidth <= plainTo;
    };
    if (plain(k) || plain(k + 1)) w.texturelessPairs.push_back(int(k));
    const int overlapFrom = xs[k + 1], overlapTo = xs[k] + kWidth;
    const int plainPart =
        std::max(0, std::min(overlapTo, plainTo) - std::max(overlapFrom, plainFrom));
    if (overlapTo - overlapFrom - plainPart >= 100) w.texturedPairs.push_back(int(k));
  }
  return w;
}

TEST(SequenceRegistration, RecoversEveryShiftOfATexturedWalkWithAnOdometryPrior) {
  const Walk w = walk(-1, -1);
  SequenceMotion motion;
  motion.travel = w.travel;
  motion.pixelsPerMetre = Eigen::Vector2d(-kTruePixelsPerMetre, 0.0);
  const auto seq = registerSequence(w.images, motion);
  ASSERT_TRUE(seq.ok()) << seq.error().message;
  ASSERT_EQ(seq->pairs.size(), w.trueShift.size());
  EXPECT_EQ(seq->count(PairSource::kHarrisNcc), int(w.trueShift.size()));
  EXPECT_TRUE(seq->alignedByMedian.empty());
  for (std::size_t i = 0; i < w.trueShift.size(); ++i) {
    const auto& r = seq->pairs[i].registration;
    EXPECT_TRUE(r.trustworthy) << "pair " << i << ": " << r.reason;
    EXPECT_NEAR(r.translation.x(), w.trueShift[i].x(), 0.5) << "pair " << i;
    EXPECT_NEAR(r.translation.y(), w.trueShift[i].y(), 0.5) << "pair " << i;
    EXPECT_NEAR(r.H(0, 2), w.trueShift[i].x(), 0.5) << "pair " << i;
  }
}

TEST(SequenceRegistration, PerPairPriorsGuideTheSearchWhereOneScaleTimesTravelMisleads) {
  // A robot that turns between images: the shifts are not proportional to its travel. Here the
  // travel says every step is the mean one (off by up to 8 px), the search window is 4 px and
  // no fallback may rescue a pair; the poses' per-pair prediction (2 px off) finds them all.
  const Walk w = walk(-1, -1);
  SequenceOptions options;
  options.searchRadius = 4.0;
  options.fallbacks.clear();
  options.alignTexturelessByMedian = false;
  SequenceMotion misleading;
  misleading.travel.assign(w.travel.size(), 36.0 / kTruePixelsPerMetre);
  misleading.pixelsPerMetre = Eigen::Vector2d(-kTruePixelsPerMetre, 0.0);
  const auto byTravel = registerSequence(w.images, misleading, options);
  ASSERT_TRUE(byTravel.ok());
  int wrong = 0;
  for (std::size_t i = 0; i < w.trueShift.size(); ++i)
    wrong += byTravel->pairs[i].source == PairSource::kFailed ||
             std::abs(byTravel->pairs[i].registration.translation.x() - w.trueShift[i].x()) > 0.5;
  EXPECT_GT(wrong, 0) << "the test needs pairs that the travel alone misleads";

  SequenceMotion posed = misleading;
  for (std::size_t i = 0; i < w.trueShift.size(); ++i)
    posed.priors.push_back(w.trueShift[i] + Eigen::Vector2d(i % 2 ? 2.0 : -2.0, 1.0));
  const auto byPriors = registerSequence(w.images, posed, options);
  ASSERT_TRUE(byPriors.ok()) << byPriors.error().message;
  ASSERT_TRUE(byPriors->complete());
  for (std::size_t i = 0; i < w.trueShift.size(); ++i)
    EXPECT_NEAR(byPriors->pairs[i].registration.translation.x(), w.trueShift[i].x(), 0.5) << "pair " << i;

  posed.priors.pop_back();
  EXPECT_FALSE(registerSequence(w.images, posed, options).ok());
}

TEST(SequenceRegistration, AnyPairsOfTheSetAreRegisteredOverLongerBaselines) {
  // Images two, four and eight steps apart: each translation is the sum of the steps between.
  const Walk w = walk(-1, -1);
  const auto across = [&](int from, int to) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int k = from; k < to; ++k) sum += w.trueShift[std::size_t(k)];
    return sum;
  };
  std::vector<PairRequest> requests;
  for (const auto& [from, to] : std::vector<std::pair<int, int>>{{0, 2}, {3, 7}, {10, 18}, {5, 6}})
    requests.push_back({from, to, across(from, to) + Eigen::Vector2d(3.0, -2.0)});
  requests.push_back({1, 3, std::nullopt});  // no prior: the whole image is searched
  const auto pairs = registerPairs(w.images, requests);
  ASSERT_TRUE(pairs.ok()) << pairs.error().message;
  ASSERT_EQ(pairs->size(), requests.size());
  for (std::size_t r = 0; r < requests.size(); ++r) {
    const Eigen::Vector2d truth = across(requests[r].from, requests[r].to);
    EXPECT_NE((*pairs)[r].source, PairSource::kFailed) << "pair " << r;
    EXPECT_NEAR((*pairs)[r].registration.translation.x(), truth.x(), 0.5) << "pair " << r;
    EXPECT_NEAR((*pairs)[r].registration.translation.y(), truth.y(), 0.5) << "pair " << r;
  }
  const auto outside = registerPairs(w.images, {{0, int(w.images.size()), std::nullopt}});
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("does not exist"), std::string::npos);
  EXPECT_FALSE(registerPairs({w.images[0], GrayImage{}}, {{0, 1, std::nullopt}}).ok());
}

TEST(SequenceRegistration, WithoutPriorsTheShiftsAreFoundAndChainedInOrder) {
  const Walk w = walk(-1, -1);
  SequenceOptions options;
  options.threads = 3;  // chunks that start without a prior
  const auto seq = registerSequence(w.images, {}, options);
  ASSERT_TRUE(seq.ok());
  ASSERT_TRUE(seq->complete());
  for (std::size_t i = 0; i < w.trueShift.size(); ++i)
    EXPECT_NEAR(seq->pairs[i].registration.translation.x(), w.trueShift[i].x(), 0.5)
        << "pair " << i;
  // translationOnly: the pairs' H are pure shifts by the same translations.
  options.translationOnly = true;
  const auto shifts = registerSequence(w.images, {}, options);
  ASSERT_TRUE(shifts.ok());
  for (std::size_t i = 0; i < w.trueShift.size(); ++i) {
    const Eigen::Matrix3d& H = shifts->pairs[i].registration.H;
    EXPECT_NEAR(H(0, 2), w.trueShift[i].x(), 0.5);
    EXPECT_DOUBLE_EQ(H(0, 0), 1.0);
    EXPECT_DOUBLE_EQ(H(2, 0), 0.0);
  }
}

TEST(SequenceRegistration, ATexturelessStretchIsAlignedByTheMedianPixelsPerMetre) {
  // Images whose crop lies wholly on the plain stretch have no texture to match.
  const Walk w = walk(200, 200 + kWidth + 110);
  ASSERT_GE(w.texturelessPairs.size(), 3u);
  ASSERT_GE(w.texturedPairs.size(), 12u);
  SequenceMotion motion;
  motion.travel = w.travel;
  motion.pixelsPerMetre = Eigen::Vector2d(-200.0, 0.0);  // a wrong wall distance: only a prior
  const auto seq = registerSequence(w.images, motion);
  ASSERT_TRUE(seq.ok());
  ASSERT_TRUE(seq->complete());
  for (int i : w.texturelessPairs)
    EXPECT_TRUE(std::count(seq->alignedByMedian.begin(), seq->alignedByMedian.end(), i))
        << "pair " << i;
  ASSERT_TRUE(seq->medianPixelsPerMetre.has_value());
  // Learned from the textured pairs, not the prior's 200.
  EXPECT_NEAR(seq->medianPixelsPerMetre->x(), -kTruePixelsPerMetre, 0.02 * kTruePixelsPerMetre);
  for (std::size_t i = 0; i < w.trueShift.size(); ++i) {
    const SequencePair& p = seq->pairs[i];
    const bool plain = std::count(w.texturelessPairs.begin(), w.texturelessPairs.end(), int(i));
    const bool textured = std::count(w.texturedPairs.begin(), w.texturedPairs.end(), int(i));
    if (plain) {
      EXPECT_TRUE(p.textureless) << "pair " << i;
    }
    if (textured) {
      EXPECT_NE(p.source, PairSource::kMedianOfTravel) << "pair " << i;
    }
    const bool byMedian = p.source == PairSource::kMedianOfTravel;
    EXPECT_NEAR(p.registration.translation.x(), w.trueShift[i].x(), byMedian ? 3.0 : 0.5)
        << "pair " << i << (byMedian ? " (median)" : "");
    if (byMedian) {
      EXPECT_NEAR(p.registration.H(0, 2), p.registration.translation.x(), 1e-9);
    }
  }
}

TEST(SequenceRegistration, WithoutTravelTheMedianTranslationAlignsTheTexturelessPairs) {
  const Walk w = walk(200, 200 + kWidth + 110);
  const auto seq = registerSequence(w.images);
  ASSERT_TRUE(seq.ok());
  ASSERT_TRUE(seq->complete());
  ASSERT_TRUE(seq->medianTranslation.has_value());
  EXPECT_FALSE(seq->medianPixelsPerMetre.has_value());
  for (int i : seq->alignedByMedian)
    EXPECT_DOUBLE_EQ(seq->pairs[std::size_t(i)].registration.translation.x(),
                     seq->medianTranslation->x());
  for (int i : w.texturelessPairs)
    EXPECT_TRUE(std::count(seq->alignedByMedian.begin(), seq->alignedByMedian.end(), i));
}

TEST(SequenceRegistration, BadInputIsAnErrorAndAnUnalignablePairIsMarkedFailed) {
  EXPECT_FALSE(registerSequence({}).ok());
  const Walk w = walk(-1, -1);
  EXPECT_FALSE(registerSequence({w.images[0]}).ok());
  EXPECT_FALSE(registerSequence({w.images[0], GrayImage{}}).ok());
  SequenceMotion wrongLength;
  wrongLength.travel = {0.1};
  EXPECT_FALSE(registerSequence(w.images, wrongLength).ok());
  // Two plain images and nothing to learn a median from: failed, not a guess.
  const GrayImage plain{kWidth, kHeight, std::vector<std::uint8_t>(kWidth * kHeight, 90)};
  const auto seq = registerSequence({plain, plain});
  ASSERT_TRUE(seq.ok());
  EXPECT_EQ(seq->pairs[0].source, PairSource::kFailed);
  EXPECT_FALSE(seq->complete());
}

}  // namespace
}  // namespace cicerone::imaging
