#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/export/session_results.h"
#include "core/texturing/texture_plan.h"

namespace cicerone::exporting {

/// Which of a session's camera images texture the walls: one every min_step of motion (or
/// min_turn of turning), so that a robot standing still does not pile up images.
struct FrameSelection {
  double min_step = 0.1;  ///< m the base moves between two images that are kept
  double min_turn = 0.1;  ///< rad, or turns
};

struct SessionFrames {
  std::vector<texturing::PosedFrame> frames;
  int images_in_journal = 0;
  int undecodable = 0;  ///< images the journal holds but that could not be decoded (skipped)
};

/// The journal's camera images of the session at `path` (read only), each with the base pose
/// that `trajectory` gives at its time (texturing::poseAtTime; images outside it are left out).
Result<SessionFrames> posedFramesFromSession(const std::string& path,
                                             const std::vector<TrajectoryPose>& trajectory,
                                             const FrameSelection& selection = {});

}  // namespace cicerone::exporting
