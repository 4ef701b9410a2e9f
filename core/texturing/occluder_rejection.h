#pragma once
// Internal to core/texturing: things in front of a wall that the plan does not know (pillars,
// furniture, people) land on different texels in images from different places, the wall
// itself on the same ones: texels where an image disagrees with the median of all the images
// there are not taken from it.

#include <vector>

#include "core/texturing/coarse_view.h"

namespace cicerone::texturing {

/// Sets each view's `keep` mask: 0 where some colour channel (times the view's gain) is farther
/// than max(abs_threshold, rel_threshold * median) from the median of the views at that
/// texel (at least three views needed), grown by two texels to take the occluders' blurred edges.
void rejectInconsistent(std::vector<CoarseView>& views, const std::vector<double>& gains, double abs_threshold,
                        double rel_threshold);

}  // namespace cicerone::texturing
