#include "core/pipeline/offline_plan.h"

#include "core/modeling/map_scan.h"
#include "core/modeling/plan_evaluator.h"

namespace cicerone::pipeline {

OfflinePlan offlinePlan(const std::vector<sensors::Message>& messages,
                        const std::vector<exporting::TrajectoryPose>& live_trajectory,
                        const modeling::ExtractionOptions& options, const slam::SlamOptions& slam_options,
                        const std::function<bool(double)>& progress, bool use_map) {
  OfflinePlan out;
  // SLAM is most of the time (the extraction takes well under a second).
  out.slam = slam::runOfflineSlam(messages, slam_options, [&](std::size_t done, std::size_t total) {
    return !progress || progress(0.9 * double(done) / double(std::max<std::size_t>(total, 1)));
  });
  if (out.slam.report.cancelled || (progress && !progress(0.9))) {
    out.cancelled = true;
    return out;
  }
  const auto scans = modeling::scansInMapFrame(messages, out.slam.trajectory, options.selection);
  out.plan = modeling::extractFloorPlan(scans, use_map ? &out.slam.map : nullptr, options, &out.extraction);
  for (const auto& p : out.slam.trajectory) out.trajectory.push_back({p.time, p.pose});
  out.frame = exporting::fitFrameChange(out.trajectory, live_trajectory);
  if (out.frame) {
    out.plan = modeling::transformPlan(out.plan, out.frame->T_to_from);
    out.trajectory = exporting::transformTrajectory(out.trajectory, out.frame->T_to_from);
  }
  if (progress) progress(1.0);
  return out;
}

}  // namespace cicerone::pipeline
