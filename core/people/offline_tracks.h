#pragma once

#include <deque>
#include <utility>
#include <vector>

#include "core/people/people_frame.h"

namespace cicerone::people {

struct OfflineTracksOptions {
  /// s each frame is held back: what the tracker learns later may change it.
  double lag = 3.0;
  /// s either side of a scan over which a person's measurements are fitted (a straight walk at
  /// constant speed, weighted by a tricube in time): about a gait cycle either side, so that
  /// the leg seen alone on alternate steps averages out to her centre, and at the first and
  /// last scans of a glimpse the legs seen together outweigh the lone leading or trailing one.
  /// (±0.5 s unweighted, before: 0.11-0.14 m mean error in rooms A and C against 0.08 now.)
  /// 0: no smoothing.
  double smoothing_half_window = 1.25;
  /// s a fit with measurements on one side of the scan only must span (0: never one-sided).
  double one_sided_min_span = 0.3;
  double two_leg_sigma = 0.06;  ///< m, as the tracker weighs a leg pair's midpoint
  /// m, and one leg: the tracker's 0.16 m times √5. Over a fit's window the same standing leg
  /// is seen for a whole stance (about five scans at 10 Hz) while she walks on, so its error is
  /// one draw per stance, not per scan; and at the edges of a glimpse the lone leg is the
  /// leading or the trailing one. (Room C's mean error: 0.100 m with 0.25, 0.083 m with this.)
  double one_leg_sigma = 0.36;
};

/// Reading a recorded log offline (`cicerone-cli people`): each scan's frame is held back for
/// `lag` seconds, as any offline tracker may, knowing what came next.
/// - A person confirmed later (the motion test needs 0.6 s of walking, more when she is half
///   hidden) is also reported at the scans that saw her before, from the tracker's backlog.
/// - Each reported position is the weighted straight-line fit of her measurements over about a
///   gait cycle around the scan, instead of the filter's causal estimate, which swings towards
///   whichever leg the laser sees.
/// Frames come out in order, complete. Live FOLLOW never waits for this: it acts on the
/// tracker's own frames.
class OfflineTracks {
 public:
  explicit OfflineTracks(OfflineTracksOptions options = {}) : options_(options) {}

  /// Takes the tracker's frame of the newest scan; returns the frames now older than the lag.
  std::vector<PeopleFrame> push(const PeopleFrame& frame);
  /// The frames still held (the end of the log).
  std::vector<PeopleFrame> finish();

  /// People added to frames from backlogs so far.
  long backfilled() const { return backfilled_; }

 private:
  struct Held {
    PeopleFrame frame;
    std::vector<std::pair<int, PeopleFrame::Measurement>> measured;  ///< by person id
  };
  void backfill(const PeopleFrame::Backlog& backlog);
  void smooth(std::size_t index);
  std::vector<PeopleFrame> release(double newest, bool all);

  OfflineTracksOptions options_;
  /// Frames in order; the first `emitted_` are out already and kept only as the past of the
  /// fitting window.
  std::deque<Held> held_;
  std::size_t emitted_ = 0;
  long backfilled_ = 0;
};

}  // namespace cicerone::people
