#include "core/imaging/image_file.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace cicerone::imaging {

Result<GrayImage> readGrayImage(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Error{path + ": no such file"};
  cv::Mat mat;
  try {
    mat = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    return Error{path + ": cannot be decoded as an image (" + e.what() + ")"};
  }
  if (mat.empty()) return Error{path + ": not an image (or a format OpenCV cannot read)"};
  GrayImage image;
  image.width = mat.cols;
  image.height = mat.rows;
  image.pixels.resize(std::size_t(mat.cols) * std::size_t(mat.rows));
  for (int y = 0; y < mat.rows; ++y) {
    const std::uint8_t* row = mat.ptr<std::uint8_t>(y);
    std::copy(row, row + mat.cols, image.pixels.begin() + std::ptrdiff_t(y) * mat.cols);
  }
  return image;
}

}  // namespace cicerone::imaging
