#include "core/imaging/image_mosaic.h"

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/imaging/cv_image_view.h"
#include "core/imaging/parallel.h"

namespace cicerone::imaging {
namespace {

// Feathering weight: distance to the nearest border, so overlaps fade from one image to the next.
cv::Mat featherWeight(cv::Size size) {
  cv::Mat w(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    float* row = w.ptr<float>(y);
    for (int x = 0; x < size.width; ++x)
      row[x] = float(std::min(std::min(x + 1, size.width - x), std::min(y + 1, size.height - y)));
  }
  return w;
}

// The pixels the image covers once mapped by H (its outline's bounding box, one pixel wider).
cv::Rect outlineBox(const Eigen::Matrix3d& H, cv::Size size) {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  const double w = size.width - 1.0, h = size.height - 1.0;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                   Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
    const Eigen::Vector2d p = (H * c.homogeneous()).hnormalized();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const int x0 = int(std::floor(lo.x())) - 1, y0 = int(std::floor(lo.y())) - 1;
  return {x0, y0, int(std::ceil(hi.x())) + 2 - x0, int(std::ceil(hi.y())) + 2 - y0};
}

// Adds one image, warped by toCanvas and weighted by its feathering, into the canvas's `box`.
// The image is warped in 8 bits (the mosaic is 8-bit) and by warpAffine when H is affine.
void accumulate(const cv::Mat& image, const cv::Mat& feather, const Eigen::Matrix3d& toCanvas,
                const cv::Rect& box, cv::Mat& sum, cv::Mat& weightSum) {
  Eigen::Matrix3d toBox = Eigen::Matrix3d::Identity();
  toBox(0, 2) = -box.x;
  toBox(1, 2) = -box.y;
  const Eigen::Matrix3d H = toBox * toCanvas;
  cv::Mat warped, weight;
  if (std::abs(H(2, 0)) < 1e-12 && std::abs(H(2, 1)) < 1e-12) {
    const cv::Mat A = cvMatrix(H / H(2, 2)).rowRange(0, 2);
    cv::warpAffine(image, warped, A, box.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::warpAffine(feather, weight, A, box.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  } else {
    const cv::Mat M = cvMatrix(H);
    cv::warpPerspective(image, warped, M, box.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::warpPerspective(feather, weight, M, box.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  }
  for (int y = 0; y < box.height; ++y) {
    const cv::Vec3b* p = warped.ptr<cv::Vec3b>(y);
    const float* w = weight.ptr<float>(y);
    cv::Vec3f* s = sum.ptr<cv::Vec3f>(box.y + y) + box.x;
    float* ws = weightSum.ptr<float>(box.y + y) + box.x;
    for (int x = 0; x < box.width; ++x) {
      if (w[x] <= 0.0f) continue;
      s[x] += cv::Vec3f(p[x][0], p[x][1], p[x][2]) * w[x];
      ws[x] += w[x];
    }
  }
}

// Warps and blends colour images (BGR) into the first one's frame, writes the result. Each image
// is warped only into the bounding box of its outline on the canvas, not the whole canvas: a
// corridor's mosaic is 15 images wide.
Result<MosaicSummary> blend(const std::vector<cv::Mat>& images,
                            const std::vector<std::string>& names,
                            const std::vector<Eigen::Matrix3d>& pairH, const std::string& outPath,
                            const MosaicOptions& options) {
  const std::vector<Eigen::Matrix3d> toFirst = chainToFirst(pairH);
  // The canvas: the bounding box of every warped outline.
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (std::size_t k = 0; k < images.size(); ++k) {
    const double w = images[k].cols - 1.0, h = images[k].rows - 1.0;
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                     Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
      const Eigen::Vector3d p = toFirst[k] * c.homogeneous();
      if (p.z() <= 1e-9 || !p.allFinite())
        return Error{"image " + std::to_string(k + 1) + " (" + names[k] +
                     ") maps to infinity in the first image's frame"};
      lo = lo.cwiseMin(p.hnormalized());
      hi = hi.cwiseMax(p.hnormalized());
    }
  }
  const double width = std::ceil(hi.x() - std::floor(lo.x())) + 1;
  const double height = std::ceil(hi.y() - std::floor(lo.y())) + 1;
  if (width > options.maxSide || height > options.maxSide)
    return Error{"the mosaic would be " + std::to_string(long(width)) + " x " +
                 std::to_string(long(height)) + " px: a pair's homography is degenerate"};
  const cv::Size canvas{static_cast<int>(width), static_cast<int>(height)};
  Eigen::Matrix3d offset = Eigen::Matrix3d::Identity();
  offset(0, 2) = -std::floor(lo.x());
  offset(1, 2) = -std::floor(lo.y());

  // Vertical stripes of the canvas, one per thread: each warps the part of every image that
  // falls in its stripe, so no two threads write the same pixel.
  cv::Mat sum = cv::Mat::zeros(canvas, CV_32FC3);
  cv::Mat weightSum = cv::Mat::zeros(canvas, CV_32F);
  const int stripes = std::max(1, std::min(options.threads, canvas.width / 64));
  const OpenCvThreadsOff openCvOff(stripes > 1);
  std::atomic<bool> failed{false};
  parallelFor(stripes, stripes, [&](int s) {
    const int x0 = s * canvas.width / stripes, x1 = (s + 1) * canvas.width / stripes;
    const cv::Rect stripe(x0, 0, x1 - x0, canvas.height);
    cv::Mat feather;
    try {  // an exception must not leave a worker thread
      for (std::size_t k = 0; k < images.size(); ++k) {
        const Eigen::Matrix3d toCanvas = offset * toFirst[k];
        const cv::Rect box = outlineBox(toCanvas, images[k].size()) & stripe;
        if (box.empty()) continue;
        if (feather.size() != images[k].size()) feather = featherWeight(images[k].size());
        accumulate(images[k], feather, toCanvas, box, sum, weightSum);
      }
    } catch (const cv::Exception&) {
      failed = true;
    }
  });
  if (failed)
    return Error{"cannot blend the mosaic (" + std::to_string(canvas.width) + " x " +
                 std::to_string(canvas.height) + " px)"};
  cv::Mat mosaic(canvas, CV_8UC3);
  for (int y = 0; y < canvas.height; ++y) {
    const cv::Vec3f* s = sum.ptr<cv::Vec3f>(y);
    const float* w = weightSum.ptr<float>(y);
    cv::Vec3b* out = mosaic.ptr<cv::Vec3b>(y);
    for (int x = 0; x < canvas.width; ++x) {
      const float inv = w[x] > 1e-6f ? 1.0f / w[x] : 0.0f;
      out[x] = cv::Vec3b(cv::saturate_cast<std::uint8_t>(s[x][0] * inv),
                         cv::saturate_cast<std::uint8_t>(s[x][1] * inv),
                         cv::saturate_cast<std::uint8_t>(s[x][2] * inv));
    }
  }
  try {
    if (!cv::imwrite(outPath, mosaic)) return Error{outPath + ": cannot write the mosaic"};
  } catch (const cv::Exception& e) {
    return Error{outPath + ": cannot write the mosaic (" + e.what() + ")"};
  }
  MosaicSummary summary;
  summary.width = canvas.width;
  summary.height = canvas.height;
  summary.originInFirst = Eigen::Vector2d(std::floor(lo.x()), std::floor(lo.y()));
  return summary;
}

}  // namespace

std::vector<Eigen::Matrix3d> chainToFirst(const std::vector<Eigen::Matrix3d>& pairH) {
  std::vector<Eigen::Matrix3d> toFirst{Eigen::Matrix3d::Identity()};
  for (const auto& H : pairH) {
    Eigen::Matrix3d next = toFirst.back() * H.inverse();  // k+1 -> k -> ... -> 0
    if (std::abs(next(2, 2)) > 1e-15) next /= next(2, 2);
    toFirst.push_back(next);
  }
  return toFirst;
}

Result<MosaicSummary> writeMosaic(const std::vector<std::string>& paths,
                                  const std::vector<Eigen::Matrix3d>& pairH,
                                  const std::string& outPath, const MosaicOptions& options) {
  if (paths.empty()) return Error{"no images"};
  if (pairH.size() + 1 != paths.size())
    return Error{std::to_string(paths.size()) + " images need " + std::to_string(paths.size() - 1) +
                 " pair homographies, got " + std::to_string(pairH.size())};
  std::vector<cv::Mat> images;
  for (const auto& path : paths) {
    cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    if (image.empty()) return Error{path + ": not an image"};
    images.push_back(image);
  }
  return blend(images, paths, pairH, outPath, options);
}

Result<MosaicSummary> writeMosaicOf(const std::vector<RgbPixels>& images,
                                    const std::vector<Eigen::Matrix3d>& pairH,
                                    const std::string& outPath, const MosaicOptions& options) {
  if (images.empty()) return Error{"no images"};
  if (pairH.size() + 1 != images.size())
    return Error{std::to_string(images.size()) + " images need " +
                 std::to_string(images.size() - 1) + " pair homographies, got " +
                 std::to_string(pairH.size())};
  std::vector<cv::Mat> bgr;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < images.size(); ++k) {
    const RgbPixels& im = images[k];
    names.push_back("image " + std::to_string(k + 1));
    if (im.width <= 0 || im.height <= 0 ||
        im.pixels.size() != std::size_t(im.width) * std::size_t(im.height) * 3)
      return Error{names.back() + ": not a " + std::to_string(im.width) + " x " +
                   std::to_string(im.height) + " RGB image"};
    cv::Mat m;
    cv::cvtColor(cv::Mat(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.pixels.data())),
                 m, cv::COLOR_RGB2BGR);
    bgr.push_back(m);
  }
  return blend(bgr, names, pairH, outPath, options);
}

}  // namespace cicerone::imaging
