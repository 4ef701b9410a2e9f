#include "core/export/session_frames.h"

#include <cmath>
#include <variant>

#include "core/geometry/angle.h"
#include "core/io/message_codec.h"
#include "core/io/session_store.h"
#include "core/texturing/frame_poses.h"

namespace cicerone::exporting {

Result<SessionFrames> posedFramesFromSession(const std::string& path,
                                             const std::vector<TrajectoryPose>& trajectory,
                                             const FrameSelection& selection) {
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
  if (!store) return store.error();
  std::vector<double> stamps;
  std::vector<geometry::Pose2> poses;
  for (const auto& p : trajectory) {
    if (!stamps.empty() && p.timestamp <= stamps.back()) continue;
    stamps.push_back(p.timestamp);
    poses.push_back(p.pose);
  }
  SessionFrames out;
  for (std::int64_t after = 0;;) {
    auto records = (*store)->readJournal(after, 2000);
    if (!records) return records.error();
    if (records->empty()) break;
    for (const auto& r : *records) {
      after = r.seq;
      if (r.kind != io::MessageKind::CameraFrame) continue;
      ++out.images_in_journal;
      const auto pose = texturing::poseAtTime(stamps, poses, r.stamp);
      if (!pose) continue;
      if (!out.frames.empty()) {
        const auto& last = out.frames.back().T_map_base;
        if (last.distanceTo(*pose) < selection.min_step &&
            std::abs(geometry::wrapAngle(pose->theta() - last.theta())) < selection.min_turn)
          continue;
      }
      // A garbled image is skipped (and counted): the others still texture the walls.
      auto message = io::decodeMessage(r.kind, r.payload.data(), r.payload.size(), (*store)->where(r.seq));
      auto* frame = message ? std::get_if<sensors::CameraFrame>(&*message) : nullptr;
      if (!frame || !frame->image) {
        ++out.undecodable;
        continue;
      }
      out.frames.push_back({std::move(*frame), *pose});
    }
  }
  return out;
}

}  // namespace cicerone::exporting
