#pragma once
// Internal to core/texturing: exposure gains from overlapping images (Brown & Lowe 2007, §6).

#include <vector>

namespace cicerone::texturing {

/// What images i and j share: the number of texels both saw and the mean grey level of each
/// over them.
struct Overlap {
  int i = 0, j = 0;
  double texels = 0.0;
  double mean_i = 0.0, mean_j = 0.0;
};

/// One gain per image minimising sum over overlaps N_ij ((g_i m_i - g_j m_j)^2 / sigma_noise^2
/// + (1 - g_i)^2 / sigma_gain^2): the prior keeps the gains near 1 and fixes the common scale.
std::vector<double> solveGains(int images, const std::vector<Overlap>& overlaps, double sigma_noise,
                               double sigma_gain);

}  // namespace cicerone::texturing
