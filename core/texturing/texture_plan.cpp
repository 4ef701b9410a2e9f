#include "core/texturing/texture_plan.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "core/texturing/face_corner_lines.h"
#include "core/texturing/face_outline.h"
#include "core/texturing/face_views.h"
#include "core/texturing/gain_compensation.h"
#include "core/texturing/misregistration.h"
#include "core/texturing/mosaic_alignment.h"
#include "core/texturing/occluder_rejection.h"
#include "core/texturing/rectification.h"
#include "core/texturing/view_alignment.h"

namespace cicerone::texturing {
namespace {

constexpr std::uint8_t kPlainWall[3] = {219, 214, 201};  // the exporters' plain wall colour
constexpr double kMinOverlapArea = 0.01;                  // m² two images must share to count

CoarseView coarseView(const FaceView& v, const WallFace& face, const sensors::RgbImage& image, double min_cos) {
  CoarseView c;
  c.rect = cv::Rect(v.j0, v.i0, v.j1 - v.j0, v.i1 - v.i0);
  const cv::Mat rgb = rectify(v, image);
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(c.grey, CV_32F);
  rgb.convertTo(c.rgb, CV_32FC3);
  c.weight = cv::Mat::zeros(c.rect.size(), CV_32F);
  for (int i = v.i0; i < v.i1; ++i) {
    float* w = c.weight.ptr<float>(i - v.i0);
    for (int j = v.j0; j < v.j1; ++j) {
      bool seen = false;
      w[j - v.j0] = float(viewWeight(v, face, j, i, min_cos, seen));
    }
  }
  return c;
}

struct PairStats {
  Overlap overlap;
  double ncc = 0.0;
};

/// Grey-level means and the NCC of two views over the texels both take (and keep, once the
/// occluders are known).
std::optional<PairStats> compare(const CoarseView& a, const CoarseView& b, double min_texels) {
  const cv::Rect r = a.rect & b.rect;
  if (r.area() < min_texels) return std::nullopt;
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    const float* wa = a.weight.ptr<float>(y - a.rect.y) - a.rect.x;
    const float* wb = b.weight.ptr<float>(y - b.rect.y) - b.rect.x;
    const float* ga = a.grey.ptr<float>(y - a.rect.y) - a.rect.x;
    const float* gb = b.grey.ptr<float>(y - b.rect.y) - b.rect.x;
    const std::uint8_t* ka = a.keep.empty() ? nullptr : a.keep.ptr<std::uint8_t>(y - a.rect.y) - a.rect.x;
    const std::uint8_t* kb = b.keep.empty() ? nullptr : b.keep.ptr<std::uint8_t>(y - b.rect.y) - b.rect.x;
    for (int x = r.x; x < r.x + r.width; ++x) {
      if (wa[x] <= 0.f || wb[x] <= 0.f) continue;
      if ((ka && !ka[x]) || (kb && !kb[x])) continue;
      n += 1;
      sa += ga[x], sb += gb[x];
      saa += double(ga[x]) * ga[x], sbb += double(gb[x]) * gb[x], sab += double(ga[x]) * gb[x];
    }
  }
  if (n < min_texels) return std::nullopt;
  PairStats s;
  s.overlap.texels = n;
  s.overlap.mean_i = sa / n;
  s.overlap.mean_j = sb / n;
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n, cab = sab - sa * sb / n;
  s.ncc = va > 1e-9 && vb > 1e-9 ? cab / std::sqrt(va * vb) : 0.0;
  return s;
}

/// What the coarse pass found: the views at the coarse resolution (slot[k] for view k, -1 when
/// it has none) with their occluder masks, and the gains.
struct CoarsePass {
  WallFace face;
  std::vector<CoarseView> views;
  std::vector<int> slot;
  std::vector<double> gains;
};

/// Gains, occluders and quality from the overlaps of the views at the coarse resolution.
CoarsePass measureOverlaps(const modeling::FloorPlan& plan, const WallFace& fine, const std::vector<FaceView>& views,
                           const std::vector<ViewCorrection>& corrections, const std::vector<PosedFrame>& frames,
                           const TexturingOptions& options, FaceTexture& out) {
  CoarsePass pass{WallFace::make(plan.walls[size_t(fine.wall_index)], fine.wall_index, fine.side,
                                 options.overlap_metres_per_pixel),
                  {}, std::vector<int>(views.size(), -1), std::vector<double>(views.size(), 1.0)};
  for (size_t k = 0; k < views.size(); ++k) {
    auto v = viewOfFace(pass.face, plan, frames[size_t(views[k].frame)], views[k].frame, options);
    if (!v) continue;
    correctView(*v, pass.face, corrections[k]);
    pass.slot[k] = int(pass.views.size());
    pass.views.push_back(coarseView(*v, pass.face, *frames[size_t(v->frame)].frame.image, options.min_cos));
  }
  const double min_texels = kMinOverlapArea / (pass.face.su * pass.face.sv);
  auto pairs = [&](auto&& each) {
    for (size_t a = 0; a < views.size(); ++a)
      for (size_t b = a + 1; b < views.size(); ++b)
        if (pass.slot[a] >= 0 && pass.slot[b] >= 0)
          if (auto st = compare(pass.views[size_t(pass.slot[a])], pass.views[size_t(pass.slot[b])], min_texels))
            each(a, b, *st);
  };
  std::vector<Overlap> overlaps;
  pairs([&](size_t a, size_t b, PairStats& st) {
    st.overlap.i = int(a);
    st.overlap.j = int(b);
    overlaps.push_back(st.overlap);
  });
  if (options.exposure_compensation)
    pass.gains = solveGains(int(views.size()), overlaps, options.gain_sigma_noise, options.gain_sigma);
  if (options.reject_occluders) {
    std::vector<double> slot_gains(pass.views.size(), 1.0);
    for (size_t k = 0; k < views.size(); ++k)
      if (pass.slot[k] >= 0) slot_gains[size_t(pass.slot[k])] = pass.gains[k];
    rejectInconsistent(pass.views, slot_gains, options.occluder_threshold, options.occluder_relative);
    // The gains again, from what the images agree on: an occluder in the overlap biases them.
    if (options.exposure_compensation) {
      overlaps.clear();
      pairs([&](size_t a, size_t b, PairStats& st) {
        st.overlap.i = int(a);
        st.overlap.j = int(b);
        overlaps.push_back(st.overlap);
      });
      pass.gains = solveGains(int(views.size()), overlaps, options.gain_sigma_noise, options.gain_sigma);
    }
  }
  double ncc_sum = 0.0, ncc_weight = 0.0;
  pairs([&](size_t, size_t, PairStats& st) {
    ncc_sum += st.ncc * st.overlap.texels;
    ncc_weight += st.overlap.texels;
    ++out.quality_pairs;
  });
  out.quality = ncc_weight > 0.0 ? ncc_sum / ncc_weight : std::numeric_limits<double>::quiet_NaN();
  return pass;
}

FaceTexture blend(const modeling::FloorPlan& plan, const WallFace& face, const std::vector<FaceView>& views,
                  const std::vector<ViewCorrection>& corrections, const std::vector<Eigen::Vector2d>& offsets,
                  const std::vector<PosedFrame>& frames, const TexturingOptions& options, FaceTexture out) {
  out.wall_id = face.wall_id;
  out.side = face.side;
  out.metres_per_pixel_u = face.su;
  out.metres_per_pixel_v = face.sv;
  const CoarsePass coarse = measureOverlaps(plan, face, views, corrections, frames, options, out);
  const std::vector<double>& gains = coarse.gains;
  // Fine texel -> coarse texel, for the occluder masks.
  std::vector<int> coarse_col(size_t(face.width)), coarse_row(size_t(face.rows));
  for (int j = 0; j < face.width; ++j) coarse_col[size_t(j)] = std::min(coarse.face.width - 1, int((j + 0.5) * face.su / coarse.face.su));
  for (int i = 0; i < face.rows; ++i) coarse_row[size_t(i)] = std::min(coarse.face.rows - 1, int((i + 0.5) * face.sv / coarse.face.sv));

  // Weighted sums over the rectangle that some view reaches.
  cv::Rect all(views.front().j0, views.front().i0, 0, 0);
  for (const auto& v : views) all |= cv::Rect(v.j0, v.i0, v.j1 - v.j0, v.i1 - v.i0);
  cv::Mat sum = cv::Mat::zeros(all.size(), CV_32FC3), weight = cv::Mat::zeros(all.size(), CV_32F);
  cv::Mat seen = cv::Mat::zeros(all.size(), CV_8U);
  for (size_t k = 0; k < views.size(); ++k) {
    const FaceView& v = views[k];
    const cv::Mat rect = rectify(v, *frames[size_t(v.frame)].frame.image);
    const float g = float(gains[k]);
    const CoarseView* cv_view = coarse.slot[k] >= 0 && !coarse.views[size_t(coarse.slot[k])].keep.empty()
                                    ? &coarse.views[size_t(coarse.slot[k])]
                                    : nullptr;
    for (int i = v.i0; i < v.i1; ++i) {
      const cv::Vec3b* px = rect.ptr<cv::Vec3b>(i - v.i0);
      cv::Vec3f* s = sum.ptr<cv::Vec3f>(i - all.y);
      float* w = weight.ptr<float>(i - all.y);
      std::uint8_t* m = seen.ptr<std::uint8_t>(i - all.y);
      for (int j = v.j0; j < v.j1; ++j) {
        bool saw = false;
        const float wt = float(viewWeight(v, face, j, i, options.min_cos, saw));
        if (saw) m[j - all.x] = 1;
        if (wt <= 0.f) continue;
        if (cv_view) {
          const cv::Point c(coarse_col[size_t(j)], coarse_row[size_t(i)]);
          if (cv_view->rect.contains(c) && !cv_view->keep.at<std::uint8_t>(c - cv_view->rect.tl())) continue;
        }
        const cv::Vec3b& c = px[j - v.j0];
        s[j - all.x] += cv::Vec3f(c[0], c[1], c[2]) * (wt * g);
        w[j - all.x] += wt;
      }
    }
    out.frames.push_back(v.frame);
    out.outlines.push_back({v.frame, outlineOnFace(v, face)});
    out.offset_u.push_back(offsets[k].x());
    out.offset_v.push_back(offsets[k].y());
  }
  out.gains = gains;

  out.image = sensors::RgbImage(face.width, face.rows);
  out.textured.assign(size_t(face.width) * size_t(face.rows), 0);
  out.seen.assign(out.textured.size(), 0);
  size_t n_seen = 0, n_textured = 0;
  for (int i = 0; i < face.rows; ++i) {
    std::uint8_t* row = out.image.row(i);
    for (int j = 0; j < face.width; ++j) {
      std::uint8_t* p = row + 3 * j;
      std::copy(kPlainWall, kPlainWall + 3, p);
      if (!all.contains({j, i})) continue;
      const size_t t = size_t(i) * size_t(face.width) + size_t(j);
      out.seen[t] = seen.at<std::uint8_t>(i - all.y, j - all.x);
      n_seen += out.seen[t];
      const float w = weight.at<float>(i - all.y, j - all.x);
      if (w <= 1e-6f) continue;
      const cv::Vec3f c = sum.at<cv::Vec3f>(i - all.y, j - all.x) / w;
      for (int ch = 0; ch < 3; ++ch) p[ch] = cv::saturate_cast<std::uint8_t>(c[ch]);
      out.textured[t] = 1;
      ++n_textured;
    }
  }
  const double texel_area = face.su * face.sv;
  out.seen_area = double(n_seen) * texel_area;
  out.textured_area = double(n_textured) * texel_area;
  out.coverage = n_seen > 0 ? double(n_textured) / double(n_seen) : 1.0;
  return out;
}

std::optional<FaceTexture> textureWallFace(const modeling::FloorPlan& plan, int index, FaceSide side,
                                           const std::vector<PosedFrame>& frames, const TexturingOptions& options) {
  const auto& wall = plan.walls[size_t(index)];
  if (wall.length() < 1e-6 || wall.height <= 0.0 || options.metres_per_pixel <= 0.0) return std::nullopt;
  const WallFace face = WallFace::make(wall, index, side, options.metres_per_pixel);
  std::vector<FaceView> views;
  for (size_t k = 0; k < frames.size(); ++k)
    if (auto v = viewOfFace(face, plan, frames[k], int(k), options)) views.push_back(std::move(*v));
  if (views.empty()) return std::nullopt;
  FaceTexture out;
  LinesOfFrame lines_of;  // each image's vertical lines, for every corner search
  // The ways of placing the images; the face keeps the one with the best score.
  struct Candidate {
    std::string method;
    std::vector<ViewCorrection> corrections;
    std::vector<Eigen::Vector2d> offsets;
    int pairs = 0;
  };
  std::vector<Candidate> candidates{{"direct", std::vector<ViewCorrection>(views.size()),
                                     std::vector<Eigen::Vector2d>(views.size(), Eigen::Vector2d::Zero()), 0}};
  FaceRegistration registration;  // the images registered by features, with the mosaic
  if (options.align_images || options.mosaic_images) {
    // The corner lines of the views as the poses put them: where each image lies along the wall.
    std::vector<CornerLine> anchors;
    if (options.find_corner_lines && options.anchor_corners)
      anchors = findCornerLines(views, face, frames, options.corner_tolerance_px, lines_of).lines;
    if (options.align_images) {
      const ViewAlignment a = alignViews(plan, face, views, frames, options, anchors);
      if (a.moved_views > 0) candidates.push_back({"direct+aligned", a.corrections, a.offsets, a.measured_pairs});
    }
    if (options.mosaic_images) {
      registration = registerFaceImages(face, views, frames);
      out.mosaic = registration.chain;
      const ViewAlignment m = mosaicViews(face, views, options, anchors, registration);
      if (m.moved_views > 0) candidates.push_back({"mosaic", m.corrections, m.offsets, m.measured_pairs});
    }
  }
  const auto placedBy = [&](const Candidate& c) {
    std::vector<FaceView> placed = views;
    for (size_t k = 0; k < views.size(); ++k) correctView(placed[k], face, c.corrections[k]);
    return placed;
  };
  const auto cornersOf = [&](const std::vector<FaceView>& placed) {
    return options.find_corner_lines ? findCornerLines(placed, face, frames, options.corner_tolerance_px, lines_of)
                                     : FaceCornerLines{};
  };
  size_t chosen = candidates.size() - 1;  // without a measurement, the last method tried
  if (candidates.size() > 1 && options.choose_by_misregistration) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < candidates.size(); ++c) {
      const auto placed = placedBy(candidates[c]);
      PlacementCandidate score = measureMisregistration(
          plan, face, views, candidates[c].corrections, candidates[c].offsets, frames, options,
          featureResiduals(face, placed, options, registration), cornersOf(placed).lines);
      score.method = candidates[c].method;
      if (score.score < best) best = score.score, chosen = c;
      out.candidates.push_back(std::move(score));
    }
  }
  const Candidate& kept = candidates[chosen];
  views = placedBy(kept);
  out.method = kept.method;
  out.aligned_pairs = kept.pairs;
  FaceCornerLines corners = cornersOf(views);
  out.corner_lines = std::move(corners.lines);
  out.corner_sightings = corners.sightings;
  const std::vector<ViewCorrection>& corrections = kept.corrections;
  const std::vector<Eigen::Vector2d>& offsets = kept.offsets;
  return blend(plan, face, views, corrections, offsets, frames, options, std::move(out));
}

}  // namespace

const char* faceSideName(FaceSide side) { return side == FaceSide::Left ? "left" : "right"; }

std::optional<FaceTexture> textureFace(const modeling::FloorPlan& plan, int wall_id, FaceSide side,
                                       const std::vector<PosedFrame>& frames, const TexturingOptions& options) {
  for (size_t w = 0; w < plan.walls.size(); ++w)
    if (plan.walls[w].id == wall_id) return textureWallFace(plan, int(w), side, frames, options);
  return std::nullopt;
}

std::vector<FaceTexture> texturePlan(const modeling::FloorPlan& plan, const std::vector<PosedFrame>& frames,
                                     const TexturingOptions& options) {
  const size_t faces = plan.walls.size() * 2;
  std::vector<std::optional<FaceTexture>> done(faces);
  std::atomic<size_t> next{0}, finished{0};
  std::atomic<bool> cancelled{false};
  std::mutex progress_mutex;
  auto work = [&] {
    for (size_t f; !cancelled && (f = next++) < faces;) {
      done[f] = textureWallFace(plan, int(f / 2), f % 2 == 0 ? FaceSide::Left : FaceSide::Right, frames, options);
      const double fraction = double(++finished) / double(faces);
      if (options.progress) {
        std::lock_guard lock(progress_mutex);
        if (!options.progress(fraction)) cancelled = true;
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < std::max(1, options.threads); ++t) workers.emplace_back(work);
  work();
  for (auto& t : workers) t.join();
  std::vector<FaceTexture> out;
  for (auto& f : done)
    if (f) out.push_back(std::move(*f));
  return out;
}

}  // namespace cicerone::texturing
