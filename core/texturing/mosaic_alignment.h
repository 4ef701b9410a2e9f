#pragma once
// Internal to core/texturing: the museum method's mosaic (paper §4.2) as a way of placing a
// face's images. Each image is registered by features to the next one in time, and to the 4th
// and 16th after it (imaging::registerPairs: Harris + NCC windowed around the poses'
// prediction; ORB, SIFT or AKAZE between neighbours where that fails). Each pair's homography
// says where the wall content of one image lies in the other. Those relations, cut at the
// plan's ends by the images' corner lines, place the images; the poses only hold what they
// cannot see (a textureless stretch, the face's scale). The refinement of view_alignment.h
// compares the images once rectified by their poses; this compares them as taken.

#include <Eigen/Core>
#include <vector>

#include "core/texturing/face_views.h"
#include "core/texturing/placement_solve.h"
#include "core/texturing/texture_plan.h"

namespace cicerone::texturing {

/// One registered pair: the homography from view a's pixels to view b's.
struct RegisteredPair {
  int a = 0, b = 0;  ///< view indices
  Eigen::Matrix3d H;
  double sigma_px = 1.0;  ///< its registration's RMS error
};

/// The face's images registered by features, and how (FaceTexture::mosaic).
struct FaceRegistration {
  std::vector<RegisteredPair> pairs;
  MosaicChain chain;
};

/// Registers the views' images in pairs (each with the next, the 4th and the 16th after it in
/// time, when they share enough of the face; invariant features only between neighbours, where
/// Harris + NCC fails), each search windowed around the poses' prediction.
FaceRegistration registerFaceImages(const WallFace& face, const std::vector<FaceView>& views,
                                    const std::vector<PosedFrame>& frames);

/// The mosaic's placement of `views` on `face` from `registration` (corrections solved like
/// alignViews'). `anchors`: the corner lines found in the views.
ViewAlignment mosaicViews(const WallFace& face, const std::vector<FaceView>& views, const TexturingOptions& options,
                          const std::vector<CornerLine>& anchors, const FaceRegistration& registration);

/// For views placed on the face by some method, how far each registered pair still disagrees
/// with that placement (m, one value per point read across each pair's overlap): a check of
/// any placement by the features, which the refinement never saw.
std::vector<double> featureResiduals(const WallFace& face, const std::vector<FaceView>& placed,
                                     const TexturingOptions& options, const FaceRegistration& registration);

}  // namespace cicerone::texturing
