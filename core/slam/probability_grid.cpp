#include "core/slam/probability_grid.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace cicerone::slam {
namespace {

float logit(float p) { return std::log(p / (1.0f - p)); }

const int16_t kMinValue = int16_t(std::lround(logit(ProbabilityGrid::kMinProbability) *
                                              ProbabilityGrid::kLogOddsScale));
const int16_t kMaxValue = int16_t(std::lround(logit(ProbabilityGrid::kMaxProbability) *
                                              ProbabilityGrid::kLogOddsScale));

/// p for every storable log-odds value, so that reading a probability costs one lookup.
const std::vector<float> kProbabilityTable = [] {
  std::vector<float> t(size_t(kMaxValue - kMinValue + 1));
  for (int v = kMinValue; v <= kMaxValue; ++v) {
    t[size_t(v - kMinValue)] = 1.0f - 1.0f / (1.0f + std::exp(v / ProbabilityGrid::kLogOddsScale));
  }
  return t;
}();

}  // namespace

const float* const ProbabilityGrid::probability_table_ = kProbabilityTable.data() - kMinValue;

ProbabilityGrid::ProbabilityGrid(double resolution, const Eigen::Vector2d& center,
                                 int initial_cells)
    : resolution_(resolution),
      origin_(center - Eigen::Vector2d::Constant(0.5 * initial_cells * resolution)),
      width_(initial_cells),
      height_(initial_cells),
      log_odds_(size_t(initial_cells) * size_t(initial_cells), kUnknown),
      update_stamp_(log_odds_.size(), 0) {}

int16_t ProbabilityGrid::logOddsValue(float probability) {
  const float p = std::clamp(probability, kMinProbability, kMaxProbability);
  return int16_t(std::lround(logit(p) * kLogOddsScale));
}

void ProbabilityGrid::growToInclude(const Eigen::Vector2d& p) {
  Eigen::Array2i c = cellIndex(p);
  if (contains(c)) return;
  int x_offset = 0, y_offset = 0, new_width = width_, new_height = height_;
  // Double the size towards the point until it fits: amortised O(1) per inserted cell.
  while (c.x() + x_offset < 0 || c.x() + x_offset >= new_width) {
    if (c.x() + x_offset < 0) x_offset += new_width;
    new_width *= 2;
  }
  while (c.y() + y_offset < 0 || c.y() + y_offset >= new_height) {
    if (c.y() + y_offset < 0) y_offset += new_height;
    new_height *= 2;
  }
  std::vector<int16_t> grown(size_t(new_width) * size_t(new_height), kUnknown);
  std::vector<uint8_t> grown_stamp(update_stamp_.empty() ? 0 : grown.size(), 0);
  for (int y = 0; y < height_; ++y) {
    std::copy_n(log_odds_.begin() + ptrdiff_t(y) * width_, width_,
                grown.begin() + ptrdiff_t(y + y_offset) * new_width + x_offset);
    if (!update_stamp_.empty()) {
      std::copy_n(update_stamp_.begin() + ptrdiff_t(y) * width_, width_,
                  grown_stamp.begin() + ptrdiff_t(y + y_offset) * new_width + x_offset);
    }
  }
  origin_ -= resolution_ * Eigen::Vector2d(x_offset, y_offset);
  width_ = new_width;
  height_ = new_height;
  log_odds_ = std::move(grown);
  update_stamp_ = std::move(grown_stamp);
}

void ProbabilityGrid::beginUpdate() {
  if (update_stamp_.size() != log_odds_.size()) update_stamp_.assign(log_odds_.size(), 0);
  if (++generation_ == 0) {  // wrapped: forget all stamps, 0 never is a live generation
    std::fill(update_stamp_.begin(), update_stamp_.end(), 0);
    generation_ = 1;
  }
}

bool ProbabilityGrid::applyLogOdds(const Eigen::Array2i& c, int delta) {
  const int i = flatIndex(c);
  if (update_stamp_[size_t(i)] == generation_) return false;
  update_stamp_[size_t(i)] = generation_;
  const int old_value = log_odds_[size_t(i)] == kUnknown ? 0 : log_odds_[size_t(i)];
  const int16_t value = int16_t(std::clamp(old_value + delta, int(kMinValue), int(kMaxValue)));
  log_odds_[size_t(i)] = value;
  lowest_value_ = std::min(lowest_value_, value);
  return true;
}

void ProbabilityGrid::finishUpdates() {
  update_stamp_.clear();
  update_stamp_.shrink_to_fit();
}

void ProbabilityGrid::knownBounds(Eigen::Array2i& min, Eigen::Array2i& max) const {
  min = {width_, height_};
  max = {-1, -1};
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (log_odds_[size_t(y) * size_t(width_) + size_t(x)] == kUnknown) continue;
      min = min.min(Eigen::Array2i(x, y));
      max = max.max(Eigen::Array2i(x, y));
    }
  }
}

}  // namespace cicerone::slam
