#pragma once
// Internal to core/texturing: the face's ends as the images see them (paper §4.2: the plan's
// corners on the images' vertical lines).

#include <map>
#include <vector>

#include "core/imaging/vertical_lines.h"
#include "core/texturing/face_texture.h"
#include "core/texturing/face_views.h"

namespace cicerone::texturing {

struct FaceCornerLines {
  std::vector<CornerLine> lines;
  int sightings = 0;  ///< views that see an end, whether a line was found there or not
};

/// Each image's vertical lines, found once per image (by frame index) and kept for the next
/// search on the same face.
using LinesOfFrame = std::map<int, std::vector<imaging::VerticalLine>>;

/// For every view that sees one of the face's ends (inside the image by a few pixels, and not
/// hidden behind another wall), the image's vertical line (Sobel + Hough,
/// imaging::findVerticalLines) nearest the column where the view's homography puts that end,
/// within `tolerance_px`, mapped back onto the face at the camera's height.
FaceCornerLines findCornerLines(const std::vector<FaceView>& views, const WallFace& face,
                                const std::vector<PosedFrame>& frames, double tolerance_px, LinesOfFrame& lines_of);

}  // namespace cicerone::texturing
