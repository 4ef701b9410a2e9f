// cicerone-cli mosaic: an ordered image sequence registered pair by pair (i to i+1) and blended
// into one mosaic in the first image's frame (issue #7, first part).
#include <QCommandLineParser>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "core/common/text_file.h"
#include "core/imaging/image_file.h"
#include "core/imaging/image_mosaic.h"
#include "core/imaging/registration.h"
#include "core/imaging/sequence_registration.h"

namespace cicerone::cli {
namespace {

using Clock = std::chrono::steady_clock;

int fail(const std::string& message, int code = 1) {
  std::fprintf(stderr, "mosaic: %s\n", message.c_str());
  return code;
}

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string homographyLine(std::size_t i, const Eigen::Matrix3d& H) {
  const Eigen::Matrix3d n = H / H(2, 2);
  std::string line = std::to_string(i + 1) + " " + std::to_string(i + 2);
  char number[32];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      std::snprintf(number, sizeof number, " %.12g", n(r, c));
      line += number;
    }
  return line + "\n";
}

std::string pairName(std::size_t i, const std::vector<std::string>& paths) {
  return "images " + std::to_string(i + 1) + " and " + std::to_string(i + 2) + " (" + paths[i] +
         ", " + paths[i + 1] + ")";
}

void printAttempts(const imaging::PairRegistration& pair) {
  for (const auto& a : pair.attempts) {
    std::printf("      %-6s %5d matches %5d inliers  RMS %5.2f px  %5.2f s  %s\n",
                std::string(imaging::methodName(a.method)).c_str(), a.matches, a.inliers,
                a.rmsError, a.seconds,
                a.trustworthy ? "trustworthy" : ("untrustworthy: " + a.reason).c_str());
  }
}

}  // namespace

int runMosaic(const QStringList& args) {
  const auto start = Clock::now();
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Registers an ordered image sequence pair by pair (image i to i+1: Harris corners matched by "
      "normalised cross-correlation, with SIFT/AKAZE/ORB features where that fails; RANSAC; "
      "least-squares homography refined by Levenberg-Marquardt and by guided NCC matching; "
      "textureless pairs aligned by the median translation), chains the homographies into the "
      "first image's frame and writes the feathered mosaic.");
  parser.addHelpOption();
  parser.addPositionalArgument("images", "The images, in order (at least two).", "IMAGES...");
  parser.addOption({"out", "The mosaic image (PNG, JPEG, ... by extension).", "mosaic.png"});
  parser.addOption({"homographies",
                    "Also write the pair homographies: one line per pair 'i j h11 ... h33' mapping "
                    "pixels of image i to image j (from 1), h33 = 1.",
                    "H.txt"});
  parser.addOption({"method",
                    "auto (Harris + NCC around the previous pair's shift, then ORB, SIFT, AKAZE "
                    "for the pairs it does not register), all (every method on every pair, the "
                    "best by inlier count and RMS error), harris, sift, akaze or orb "
                    "(default auto).",
                    "method", "auto"});
  parser.addOption({"threads", "Pairs registered in parallel (default 2).", "n", "2"});
  parser.addOption({"verbose", "Print every method's figures for every pair."});
  parser.process(args);

  const QStringList positional = parser.positionalArguments();
  if (positional.size() < 2)
    return fail(
        "give at least two images to register (got " + std::to_string(positional.size()) + ")", 2);
  if (!parser.isSet("out")) return fail("--out mosaic.png is required", 2);
  const std::string methodText = parser.value("method").toStdString();
  const bool exhaustive = methodText == "all";
  const auto method =
      exhaustive ? imaging::RegistrationMethod::kAuto : imaging::parseMethod(methodText);
  if (!method)
    return fail("unknown --method '" + methodText + "' (auto, all, harris, sift, akaze, orb)", 2);
  bool threadsOk = false;
  const int threads = parser.value("threads").toInt(&threadsOk);
  if (!threadsOk || threads < 1)
    return fail(
        "--threads takes a positive number, not '" + parser.value("threads").toStdString() + "'",
        2);

  std::vector<std::string> paths;
  std::vector<imaging::GrayImage> images;
  for (const QString& p : positional) {
    paths.push_back(p.toStdString());
    auto image = imaging::readGrayImage(paths.back());
    if (!image) return fail(image.error().message);
    images.push_back(std::move(*image));
  }

  std::vector<Eigen::Matrix3d> pairH;
  std::string lines;
  const auto registered = [&](std::size_t i, const imaging::PairRegistration& pair,
                              const char* how) {
    std::printf("pair %zu->%zu: %-6s%s %5d inliers  RMS %.2f px  shift (%.1f, %.1f) px  %.2f s\n",
                i + 1, i + 2, how, pair.guided ? " +guided" : "        ", pair.inliers,
                pair.rmsError, pair.translation.x(), pair.translation.y(), pair.totalSeconds);
    if (parser.isSet("verbose")) printAttempts(pair);
    pairH.push_back(pair.H);
    lines += homographyLine(i, pair.H);
  };
  if (exhaustive) {
    imaging::RegistrationOptions options;
    for (std::size_t i = 0; i + 1 < images.size(); ++i) {
      const auto pair = imaging::registerPair(images[i], images[i + 1], options);
      if (!pair) return fail(pairName(i, paths) + ": " + pair.error().message);
      if (!pair->trustworthy) {
        printAttempts(*pair);
        return fail(pairName(i, paths) +
                    " cannot be registered: they do not overlap or share too little texture "
                    "(best " +
                    std::string(imaging::methodName(pair->method)) + ": " + pair->reason + ")");
      }
      registered(i, *pair, std::string(imaging::methodName(pair->method)).c_str());
    }
  } else {
    imaging::SequenceOptions options;
    options.registration.method = *method;
    options.threads = threads;
    // Without odometry, a textured pair that nothing registers most likely does not overlap.
    options.medianOnlyForTextureless = true;
    const auto seq = imaging::registerSequence(images, {}, options);
    if (!seq) return fail(seq.error().message);
    for (std::size_t i = 0; i < seq->pairs.size(); ++i) {
      const imaging::SequencePair& p = seq->pairs[i];
      if (p.source == imaging::PairSource::kFailed) {
        printAttempts(p.registration);
        return fail(pairName(i, paths) +
                    " cannot be registered: they do not overlap or share too little texture "
                    "(best " +
                    std::string(imaging::methodName(p.registration.method)) + ": " +
                    p.registration.reason + ")");
      }
    }
    for (std::size_t i = 0; i < seq->pairs.size(); ++i) {
      const imaging::SequencePair& p = seq->pairs[i];
      registered(i, p.registration,
                 p.source == imaging::PairSource::kMedianOfTravel
                     ? "median"
                     : std::string(imaging::methodName(p.registration.method)).c_str());
    }
    if (!seq->alignedByMedian.empty()) {
      std::printf("textureless, aligned by the median shift (%.1f, %.1f) px:",
                  seq->medianTranslation->x(), seq->medianTranslation->y());
      for (int i : seq->alignedByMedian) std::printf(" %d->%d", i + 1, i + 2);
      std::printf("\n");
    }
    std::printf("registration: %.2f s on %d threads\n", seq->seconds, threads);
  }
  if (parser.isSet("homographies")) {
    const std::string hPath = parser.value("homographies").toStdString();
    const Status written = writeTextFile(hPath, lines);
    if (!written) return fail(written.error().message);
    std::printf("homographies: %s (%zu pairs)\n", hPath.c_str(), pairH.size());
  }
  const std::string outPath = parser.value("out").toStdString();
  const auto mosaic = imaging::writeMosaic(paths, pairH, outPath);
  if (!mosaic) return fail(mosaic.error().message);
  std::printf("mosaic: %s (%d x %d px, %zu images)\n", outPath.c_str(), mosaic->width,
              mosaic->height, paths.size());
  std::printf("total wall time: %.2f s\n", since(start));
  return 0;
}

}  // namespace cicerone::cli
