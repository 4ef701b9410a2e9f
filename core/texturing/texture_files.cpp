#include "core/texturing/texture_files.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cicerone::texturing {
namespace {

cv::Mat bgrOf(const sensors::RgbImage& image) {
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data())), bgr,
               cv::COLOR_RGB2BGR);
  return bgr;
}

Status writePng(const std::string& path, const sensors::RgbImage& image) {
  if (image.width <= 0 || image.height <= 0) return Error{path + ": empty image"};
  try {
    if (!cv::imwrite(path, bgrOf(image))) return Error{path + ": cannot write"};
  } catch (const cv::Exception& e) {
    return Error{path + ": " + e.what()};
  }
  return Ok{};
}

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

Result<EncodedTexture> encodePng(const FaceTexture& face, int max_size) {
  if (face.width() <= 0 || face.height() <= 0) return Error{"wall " + std::to_string(face.wall_id) + ": empty texture"};
  cv::Mat bgr = bgrOf(face.image);
  const int longest = std::max(bgr.cols, bgr.rows);
  if (max_size > 0 && longest > max_size) {
    const double s = double(max_size) / longest;
    cv::resize(bgr, bgr, cv::Size(std::max(1, int(bgr.cols * s)), std::max(1, int(bgr.rows * s))), 0, 0,
               cv::INTER_AREA);
  }
  EncodedTexture out;
  if (!cv::imencode(".png", bgr, out.png)) return Error{"wall " + std::to_string(face.wall_id) + ": PNG encoding failed"};
  out.width = bgr.cols;
  out.height = bgr.rows;
  return out;
}

std::map<int, const FaceTexture*> bestFacePerWall(const std::vector<FaceTexture>& faces) {
  std::map<int, const FaceTexture*> best;
  for (const auto& f : faces) {
    auto& b = best[f.wall_id];
    if (!b || f.textured_area > b->textured_area) b = &f;
  }
  return best;
}

std::string faceFileStem(const FaceTexture& face) {
  return "wall_" + std::to_string(face.wall_id) + "_" + faceSideName(face.side);
}

Status writeTextureSet(const std::string& dir, const std::vector<FaceTexture>& faces,
                       const modeling::FloorPlan& plan, const CoverageQuery& query) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir + ": " + ec.message()};
  nlohmann::json summary;
  summary["faces"] = nlohmann::json::array();
  double seen = 0.0, textured = 0.0;
  for (const auto& f : faces) {
    const std::string file = faceFileStem(f) + ".png";
    if (auto s = writePng(dir + "/" + file, f.image); !s) return s;
    const auto [gmin, gmax] = f.gains.empty() ? std::pair{1.0, 1.0}
                                              : std::pair{*std::min_element(f.gains.begin(), f.gains.end()),
                                                          *std::max_element(f.gains.begin(), f.gains.end())};
    nlohmann::json corners = nlohmann::json::array();
    for (const auto& c : f.corner_lines)
      corners.push_back({{"image", c.frame}, {"end", c.end == 0 ? "a" : "b"}, {"offset_m", c.u - f.endU(c.end)}});
    // Every way of placing the images that was tried, and how well its images agreed.
    nlohmann::json candidates = nlohmann::json::array();
    const auto metres = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
    for (const auto& c : f.candidates)
      candidates.push_back({{"method", c.method},
                            {"misregistration_m", metres(c.misregistration)},
                            {"overlap_residual_m", metres(c.overlap_residual)},
                            {"overlap_tiles", c.overlap_tiles},
                            {"feature_residual_m", metres(c.feature_residual)},
                            {"feature_points", c.feature_points},
                            {"corner_residual_m", metres(c.corner_residual)},
                            {"corner_lines", c.corner_count}});
    summary["faces"].push_back({{"wall", f.wall_id},
                                {"side", faceSideName(f.side)},
                                {"file", file},
                                {"method", f.method},
                                {"candidates", candidates},
                                {"mosaic_chain", {{"pairs", f.mosaic.pairs},
                                                  {"harris", f.mosaic.harris},
                                                  {"invariant", f.mosaic.invariant},
                                                  {"textureless", f.mosaic.textureless},
                                                  {"median_rule", f.mosaic.median_rule},
                                                  {"failed", f.mosaic.failed}}},
                                {"width", f.width()},
                                {"height", f.height()},
                                {"metres_per_pixel", f.metres_per_pixel_u},
                                {"quality_ncc", f.quality_pairs > 0 ? nlohmann::json(finiteOr(f.quality, 0.0)) : nlohmann::json()},
                                {"quality_pairs", f.quality_pairs},
                                {"coverage", f.coverage},
                                {"seen_area_m2", f.seen_area},
                                {"textured_area_m2", f.textured_area},
                                {"images", f.frames.size()},
                                {"gain_min", gmin},
                                {"gain_max", gmax},
                                {"corner_sightings", f.corner_sightings},
                                {"corner_lines", corners}});
    seen += f.seen_area;
    textured += f.textured_area;
  }
  summary["coverage"] = seen > 0.0 ? textured / seen : 1.0;
  summary["seen_area_m2"] = seen;
  summary["textured_area_m2"] = textured;
  summary["untextured"] = nlohmann::json::array();
  for (const auto& r : untexturedRegions(faces, plan, query)) {
    summary["untextured"].push_back({{"wall", r.wall_id},
                                     {"side", faceSideName(r.side)},
                                     {"from", {r.from.x(), r.from.y()}},
                                     {"to", {r.to.x(), r.to.y()}},
                                     {"missing", r.missing},
                                     {"never_seen", r.never_seen}});
  }
  if (!faces.empty())
    if (auto s = writePng(dir + "/coverage.png", coverageImage(faces)); !s) return s;
  std::ofstream json(dir + "/textures.json");
  json << summary.dump(2) << "\n";
  if (!json) return Error{dir + "/textures.json: cannot write"};
  return Ok{};
}

}  // namespace cicerone::texturing
