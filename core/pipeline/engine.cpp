#include "core/pipeline/engine.h"

#include "core/modeling/live_map_scans.h"
#include "core/slam/live_slam.h"
#include "core/common/thread_role.h"

#include <cmath>
#include <cstdio>

namespace cicerone::pipeline {

namespace {
// After a look-around: for this long (s) the tracker still holds the curator's identity for
// re-identification, however long she has been out of view.
constexpr double kReacquireSeconds = 8.0;
}  // namespace

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

bool finitePose(const geometry::Pose2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.theta());
}

}  // namespace

Engine::Engine(EngineOptions options)
    : options_(options),
      mapping_queue_(options.mapping_queue_capacity, options.mapping_overflow),
      tracking_queue_(options.tracking_queue_capacity, OverflowPolicy::DropOldest),
      odometry_map_(options.odometry_map),
      tracking_(options.tracking),
      governor_(options.limits) {
  if (options.slam_enabled) slam_ = std::make_unique<slam::LiveSlam>(options.slam);
  snapshot_ = std::make_shared<Snapshot>();
}

Engine::~Engine() { stop(); }

void Engine::setSnapshotListener(SnapshotListener listener) {
  std::lock_guard lock(listener_mutex_);
  snapshot_listener_ = std::move(listener);
}

void Engine::setCommandListener(CommandListener listener) {
  std::lock_guard lock(control_mutex_);
  command_listener_ = std::move(listener);
}

void Engine::start() {
  if (running_.exchange(true)) return;
  start_wall_ = Clock::now();
  mapping_thread_ = std::thread([this] { mappingLoop(); });
  tracking_thread_ = std::thread([this] { trackingLoop(); });
  publisher_thread_ = std::thread([this] { publisherLoop(); });
}

void Engine::stop() {
  if (!running_.exchange(false)) return;
  mapping_queue_.close();
  tracking_queue_.close();
  publisher_wake_.notify_all();
  if (mapping_thread_.joinable()) mapping_thread_.join();
  if (tracking_thread_.joinable()) tracking_thread_.join();
  if (publisher_thread_.joinable()) publisher_thread_.join();
  publish();
}

void Engine::flush() {
  mapping_queue_.waitUntilDrained();
  tracking_queue_.waitUntilDrained();
  {
    std::lock_guard work(mapping_work_mutex_);
    pollMap(true);
  }
  publish();
}

bool Engine::accept(const sensors::Message& m) {
  const double t = sensors::timestampOf(m);
  if (!std::isfinite(t)) return false;
  if (const auto* o = std::get_if<sensors::Odometry>(&m)) return finitePose(o->pose);
  if (const auto* s = std::get_if<sensors::LaserScan>(&m)) {
    if (s->ranges.empty() || !std::isfinite(s->angle_increment) || !std::isfinite(s->angle_min))
      return false;
    if (s->has_odometry_pose && !finitePose(s->odometry_pose)) return false;
    return finitePose(s->T_base_laser);
  }
  return true;
}

void Engine::push(sensors::Message message) {
  if (const auto* said = std::get_if<sensors::CuratorEvent>(&message)) {
    applyCuratorEvent(*said);
    return;
  }
  {
    std::lock_guard lock(latest_mutex_);
    ++messages_;
    if (!accept(message)) {
      ++invalid_messages_;
      return;
    }
  }
  auto item = std::make_shared<const sensors::Message>(std::move(message));
  const double t = sensors::timestampOf(*item);
  if (journal_) journal_->record(item);
  bool for_workers = false;
  bool for_tracking = false;  // the sonar ring: obstacle avoidance only
  std::shared_ptr<const sensors::CameraFrame> new_image;
  {
    std::lock_guard lock(latest_mutex_);
    source_time_ = t;
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, sensors::LaserScan>) {
            // Aliasing constructor: the scan lives inside the shared message, no copy.
            latest_scan_ = std::shared_ptr<const sensors::LaserScan>(item, &v);
            scan_rate_.tick(t);
            for_workers = true;
          } else if constexpr (std::is_same_v<T, sensors::Odometry>) {
            latest_odometry_ = v;
            odometry_rate_.tick(t);
            for_workers = true;
          } else if constexpr (std::is_same_v<T, sensors::CameraFrame>) {
            latest_camera_ = std::shared_ptr<const sensors::CameraFrame>(item, &v);
            new_image = latest_camera_;
            camera_rate_.tick(t);
          } else if constexpr (std::is_same_v<T, sensors::GroundTruth>) {
            latest_ground_truth_ = v;
            ground_truth_rate_.tick(t);
          } else if constexpr (std::is_same_v<T, sensors::SonarRing>) {
            latest_sonar_ = std::shared_ptr<const sensors::SonarRing>(item, &v);
            other_rate_.tick(t);
            for_tracking = true;
          } else if constexpr (std::is_same_v<T, sensors::Inclination>) {
            latest_inclination_ = v;
            other_rate_.tick(t);
          } else {
            other_rate_.tick(t);
          }
        },
        *item);
  }
  // Images go through the tracking thread too: the look-around there takes scans, images and
  // odometry in the order they came, so that a lock-step run is the same every time.
  if (new_image) for_tracking = true;
  if (for_workers) {
    tracking_queue_.push(item);
    mapping_queue_.push(std::move(item));
  } else if (for_tracking) {
    tracking_queue_.push(std::move(item));
  }
}

void Engine::mappingLoop() {
  threads::setCurrentThreadRole(threads::Role::Mapping, "cic-mapping");
  for (;;) {
    auto item = mapping_queue_.pop(100ms);
    if (!item) {
      if (!running_) break;
      std::lock_guard work(mapping_work_mutex_);
      pollMap(false);  // a replay that ended, a robot standing still: nothing else would
      continue;
    }
    std::lock_guard work(mapping_work_mutex_);
    geometry::Pose2 odometry_pose;
    {
      std::lock_guard lock(mapping_mutex_);
      if (const auto* o = std::get_if<sensors::Odometry>(item->get())) {
        odometry_map_.addOdometry(*o);
      } else if (const auto* s = std::get_if<sensors::LaserScan>(item->get())) {
        odometry_map_.addScan(*s);
      }
      odometry_pose = odometry_map_.latestPose();
    }
    // Outside the mapping mutex: matching takes a millisecond or two, and the publisher
    // takes LiveSlam's own published view.
    if (slam_)
      if (const auto* s = std::get_if<sensors::LaserScan>(item->get())) {
        slam_->addScan(*s);
        // The guidance hangs its nodes on the trajectory SLAM has just extended.
        const auto anchor = slam_->latestAnchor();
        const auto view = slam_->view();
        updateMapFromOdom(*s, s->has_odometry_pose ? s->odometry_pose : odometry_pose, view.get());
        const auto people = tracking_.latestFrame();
        std::shared_ptr<const sensors::CameraFrame> camera;
        {
          std::lock_guard lock(latest_mutex_);
          camera = latest_camera_;
        }
        guidance_.onScan(*s, s->has_odometry_pose ? s->odometry_pose : odometry_pose,
                         topology::Anchor{anchor.node, anchor.relative}, view.get(), people.get(),
                         tracking_.followStatus().target_id,
                         std::shared_ptr<const sensors::LaserScan>(*item, s), std::move(camera));
        if (completion_requested_.exchange(false) && view) planCompletionNow(*view, s->timestamp);
        if (options_.look_around)
          if (auto ids = guidance_.takeNewUserNodes(); !ids.empty()) {
            // Started by the control thread at its first message after this scan, so that a
            // lock-step run (simulator, tests) starts it at the same step whatever the timing.
            std::lock_guard lock(control_mutex_);
            pending_look_around_ = std::make_pair(ids.back(), s->timestamp);
          }
        pollMap(false);
      }
    mapping_queue_.done();
  }
}

void Engine::pollMap(bool wait) {
  if (!slam_) return;
  if (auto priors = guidance_.takeAnchorPriors()) slam_->setPriors(std::move(*priors));
  if (full_optimization_requested_.exchange(false)) slam_->requestFullOptimization();
  if (wait) slam_->settle();
  else slam_->poll();
  const auto view = slam_->view();
  guidance_.refresh(view.get());
}

void Engine::updateMapFromOdom(const sensors::LaserScan& scan, const geometry::Pose2& odom,
                               const slam::SlamMapView* view) {
  // The published view lags the newest scans (it is throttled): its newest trajectory pose is
  // matched with the odometry of the scan it was made from.
  recent_odometry_.emplace_back(scan.timestamp, odom);
  if (recent_odometry_.size() > 1000) recent_odometry_.pop_front();
  if (!view || view->trajectory.empty() || view->trajectory_stamps.size() != view->trajectory.size()) return;
  const double stamp = view->trajectory_stamps.back();
  for (auto it = recent_odometry_.rbegin(); it != recent_odometry_.rend(); ++it)
    if (it->first == stamp) {
      std::lock_guard lock(control_mutex_);
      map_from_odom_ = view->trajectory.back() * it->second.inverse();
      has_map_from_odom_ = true;
      return;
    }
}

void Engine::trackingLoop() {
  threads::setCurrentThreadRole(threads::Role::Safety, "cic-tracking");
  auto last_message_wall = Clock::now();
  for (;;) {
    auto item = tracking_queue_.pop(50ms);
    if (!item) {
      if (!running_) break;
      // Watchdog: the source has gone quiet while the base was told to move. Stop it.
      if (options_.watchdog_seconds > 0.0 &&
          Clock::now() - last_message_wall > std::chrono::duration<double>(options_.watchdog_seconds)) {
        std::lock_guard lock(control_mutex_);
        if (last_command_.linear != 0.0 || last_command_.angular != 0.0) {
          last_command_ = governor_.stopNow(last_command_.timestamp);
          if (command_listener_) command_listener_(last_command_);
        }
      }
      continue;
    }
    last_message_wall = Clock::now();
    tracking_.process(**item);
    {
      // The look-around keeps the newest scan and image for its next stop.
      std::lock_guard lock(control_mutex_);
      std::visit(
          [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, sensors::LaserScan>) {
              if (v.has_odometry_pose) control_odometry_ = v.odometry_pose;  // CARMEN logs
              control_scan_ = std::shared_ptr<const sensors::LaserScan>(*item, &v);
              if (look_around_.active()) look_around_.onScan(std::shared_ptr<const sensors::LaserScan>(*item, &v));
            } else if constexpr (std::is_same_v<T, sensors::CameraFrame>) {
              if (look_around_.active()) look_around_.onImage(std::shared_ptr<const sensors::CameraFrame>(*item, &v));
            } else if constexpr (std::is_same_v<T, sensors::Odometry>) {
              control_odometry_ = v.pose;
            }
          },
          **item);
    }
    control(sensors::timestampOf(**item));
    tracking_queue_.done();
  }
}

void Engine::control(double t) {
  std::lock_guard lock(control_mutex_);
  const bool fresh = Clock::now() - teleop_time_ <
                     std::chrono::duration<double>(options_.teleop_timeout_seconds);
  sensors::VelocityCommand cmd;
  sensors::VelocityCommand look;
  const bool driving_by_hand = fresh && (teleop_linear_ != 0.0 || teleop_angular_ != 0.0);
  if (emergency_stop_) {
    look_around_.abort();  // the views taken so far stay with the node
    lookAroundCommand(t, look);
    if (completion_.active()) endCompletion(CompletionStatus::Phase::Stopped, "emergency stop");
    cmd = governor_.stopNow(t);
  } else if (driving_by_hand && (look_around_.active() || completion_.active())) {
    look_around_.abort();  // she drives by hand: that wins
    lookAroundCommand(t, look);
    if (completion_.active()) endCompletion(CompletionStatus::Phase::Stopped, "the curator drove the robot");
    cmd = governor_.update({t, teleop_linear_, teleop_angular_}, t);
  } else if (lookAroundCommand(t, look)) {
    cmd = governor_.update(look, t);
  } else if (completionCommand(t, look)) {
    cmd = governor_.update(look, t);
  } else if (const auto follow = tracking_.followRequest()) {
    // FOLLOW drives; the governor still applies the limits, and lets it reverse only while
    // fresh rear sonars hear the way behind free (it backs away from her when she comes too
    // near). A request from a scan older than the watchdog's limit is no request: the laser
    // stopped while odometry goes on, and the robot must not drive on what it last saw.
    const auto& follow_options = options_.tracking.follow;
    sensors::VelocityCommand want = *follow;
    if (options_.watchdog_seconds > 0.0 && t - follow->timestamp > options_.watchdog_seconds)
      want.linear = want.angular = 0.0;
    want.timestamp = t;
    cmd = governor_.update(want, t,
                           tracking_.rearWatched(t, follow_options.sonar_max_age, follow_options.rear_clearance));
  } else {
    sensors::VelocityCommand want{t, fresh ? teleop_linear_ : 0.0, fresh ? teleop_angular_ : 0.0};
    cmd = governor_.update(want, t);
  }
  const bool changed = cmd.linear != last_command_.linear || cmd.angular != last_command_.angular;
  // Resend a steady command now and then: the base's own watchdog expects to hear from us.
  const bool due = t - last_command_.timestamp >= 0.2 || t < last_command_.timestamp;
  if (changed || due || !command_sent_once_) {
    last_command_ = cmd;
    command_sent_once_ = true;
    if (command_listener_) command_listener_(cmd);
  }
  tracking_.commandSent(cmd);
}


void Engine::startLookAround(int node_id, double t) {
  // She is out of the laser's view for most of the turn: the tracker keeps her identity until
  // she is seen again, so that FOLLOW goes on with her, not with whoever stands nearest.
  held_target_ = tracking_.followStatus().target_id;
  tracking_.holdIdentity(held_target_);
  const geometry::Pose2 pose = control_odometry_;
  if (look_around_.active()) {
    look_around_.abort();  // a newer node: the older one keeps the views it has
    if (auto done = look_around_.takeFinished()) guidance_.attachViews(done->first, std::move(done->second));
  }
  look_around_.start(node_id, t, pose);
  guidance_.setLookingAround(true);
}

bool Engine::lookAroundCommand(double t, sensors::VelocityCommand& want) {
  // Only on a message newer than the node's scan: the control thread may be handling that very
  // step's messages while the mapping thread makes the node.
  if (pending_look_around_ && t > pending_look_around_->second)
    startLookAround(std::exchange(pending_look_around_, std::nullopt)->first, t);
  if (look_around_.active()) {
    want = look_around_.update(t, control_odometry_);
  }
  if (auto done = look_around_.takeFinished()) {
    const bool complete = done->second.complete;
    guidance_.attachViews(done->first, std::move(done->second));
    guidance_.setLookingAround(false);
    reacquire_until_ = t + kReacquireSeconds;
    if (look_around_for_completion_ == done->first && completion_.active()) {
      if (complete) ++completion_.visited;
      else ++completion_.skipped;  // cut short (something held the base): not done
      look_around_for_completion_.reset();
      nextCompletionStop(t);
    }
  }
  // Her identity is held until FOLLOW sees her again, or for kReacquireSeconds after the turn.
  if (held_target_ != 0 && !look_around_.active()) {
    const auto status = tracking_.followStatus();
    if (t > reacquire_until_ || status.state != people::FollowState::Waiting ||
        status.target_id != held_target_) {
      held_target_ = 0;
      tracking_.holdIdentity(0);
    }
  }
  return look_around_.active();
}

void Engine::startCompletion() {
  sensors::CuratorEvent said;
  said.kind = sensors::CuratorEvent::Kind::CompleteMap;
  journalCuratorEvent(std::move(said));
  if (!guidance_ended_) return guidance_.addMessage("map completion comes after QUIT: end the guidance first");
  if (!slam_) return guidance_.addMessage("map completion needs the SLAM map");
  tracking_.setFollow(false);
  std::lock_guard lock(control_mutex_);
  if (look_around_for_completion_) look_around_.abort();
  look_around_for_completion_.reset();
  route_driver_.cancel();
  completion_ = {};
  completion_.phase = CompletionStatus::Phase::Planning;
  completion_requested_ = true;  // planned on the mapping thread, at its next scan
}

void Engine::planCompletionNow(const slam::SlamMapView& slam, double t) {
  // The live map as one grid and A* through it: tens of milliseconds, on the mapping thread.
  const slam::ProbabilityGrid grid = modeling::gridFromSlamView(slam);
  topology::CompletionPlan plan =
      planCompletion(*guidance_.view(), slam.trajectory, &grid, options_.completion);
  std::lock_guard lock(control_mutex_);
  if (completion_.phase != CompletionStatus::Phase::Planning) return;  // stopped meanwhile
  completion_plan_ = std::move(plan);
  completion_.stops = int(completion_plan_.stops.size());
  completion_.planned_length = completion_plan_.length;
  for (const auto& stop : completion_plan_.stops) completion_.off_grid += stop.on_grid ? 0 : 1;
  nextCompletionStop(t);
}

void Engine::stopCompletion() {
  sensors::CuratorEvent said;
  said.kind = sensors::CuratorEvent::Kind::StopCompletion;
  journalCuratorEvent(std::move(said));
  std::lock_guard lock(control_mutex_);
  if (!completion_.active()) return;
  if (look_around_for_completion_) look_around_.abort();
  endCompletion(CompletionStatus::Phase::Stopped, "stopped by the curator");
}

CompletionStatus Engine::completionStatus() const {
  std::lock_guard lock(control_mutex_);
  return completion_;
}

void Engine::endCompletion(CompletionStatus::Phase phase, std::string message) {
  route_driver_.cancel();
  look_around_for_completion_.reset();
  completion_.phase = phase;
  completion_.message = std::move(message);
  completion_.stop = 0;
  completion_.node_id = 0;
  optimiseMapNow();  // the drive's loop closures, to convergence
}

void Engine::nextCompletionStop(double t) {
  const std::size_t next = std::size_t(completion_.stop);  // the 1-based current is the 0-based next
  if (next >= completion_plan_.stops.size()) {
    char text[96];
    std::snprintf(text, sizeof text, "%d of %d R-nodes revisited, %d skipped", completion_.visited,
                  completion_.stops, completion_.skipped);
    return endCompletion(CompletionStatus::Phase::Done, text);
  }
  completion_.stop = int(next) + 1;
  completion_.node_id = completion_plan_.stops[next].node_id;
  completion_.phase = CompletionStatus::Phase::Driving;
  route_driver_.start((map_from_odom_ * control_odometry_).translation(),
                      completion_plan_.stops[next].route, t);
}

bool Engine::completionCommand(double t, sensors::VelocityCommand& want) {
  if (!completion_.active() || look_around_for_completion_) return false;
  if (!has_map_from_odom_ || completion_.phase == CompletionStatus::Phase::Planning) {
    want = {t, 0.0, 0.0};
    return true;
  }
  const geometry::Pose2 map_pose = map_from_odom_ * control_odometry_;
  // Visitors' bodies, not only the legs in the scan (the tracker's newest frame): round each
  // person the tracker holds, and round each leg it does not take for clutter. At arm's length
  // its estimate of someone standing against the base can be far off (0.65 m in a guided
  // tour's completion drive, session 18) while her legs are still there, beside the axle,
  // where a bare return only slows the drive to a crawl.
  std::vector<Eigen::Vector2d> people;
  if (const auto frame = tracking_.latestFrame(); frame && control_scan_) {
    for (const people::TrackedPerson& p : frame->people)
      if (frame->timestamp - p.last_seen < 0.5) people.push_back(control_scan_->T_base_laser * p.position_laser);
    for (const people::LegCandidate& c : frame->candidates)
      if (!c.clutter) people.push_back(control_scan_->T_base_laser * c.position);
  }
  route_driver_.setPeople(std::move(people));
  want = route_driver_.update(t, map_pose, control_scan_.get());
  switch (route_driver_.state()) {
    case topology::DriveState::Arrived: {
      // It looks around where it stands, and the node hangs on that pose from the next scan.
      const int node = completion_.node_id;
      guidance_.reanchor(node);
      held_target_ = 0;
      look_around_.start(node, t, control_odometry_);
      guidance_.setLookingAround(true);
      look_around_for_completion_ = node;
      completion_.phase = CompletionStatus::Phase::LookingAround;
      want = {t, 0.0, 0.0};
      break;
    }
    case topology::DriveState::GaveUp:
      ++completion_.skipped;
      nextCompletionStop(t);
      want = {t, 0.0, 0.0};
      break;
    case topology::DriveState::Blocked: completion_.phase = CompletionStatus::Phase::Blocked; break;
    default: completion_.phase = CompletionStatus::Phase::Driving; break;
  }
  return true;
}

void Engine::setTeleop(double linear, double angular) {
  std::lock_guard lock(control_mutex_);
  teleop_linear_ = linear;
  teleop_angular_ = angular;
  teleop_time_ = Clock::now();
}

void Engine::journalCuratorEvent(sensors::CuratorEvent event) {
  if (!journal_) return;
  {
    std::lock_guard lock(latest_mutex_);
    event.timestamp = source_time_;
  }
  journal_->record(std::make_shared<const sensors::Message>(std::move(event)));
}

void Engine::applyCuratorEvent(const sensors::CuratorEvent& event) {
  using Kind = sensors::CuratorEvent::Kind;
  switch (event.kind) {
    case Kind::Follow: setFollow(true); return;
    case Kind::StopFollowing: setFollow(false); return;
    case Kind::SelectTarget: selectFollowTarget(event.target_id); return;
    case Kind::Quit: quitGuidance(); return;
    case Kind::EmergencyStop: setEmergencyStop(true); return;
    case Kind::ReleaseEmergencyStop: setEmergencyStop(false); return;
    case Kind::CompleteMap: startCompletion(); return;
    case Kind::StopCompletion: stopCompletion(); return;
    case Kind::NodeHere:
    case Kind::NodeThere:
    case Kind::NodeAtMapPoint: break;
  }
  GuidanceWorker::Command command;
  command.where = event.kind == Kind::NodeHere    ? GuidanceWorker::Where::Here
                  : event.kind == Kind::NodeThere ? GuidanceWorker::Where::There
                                                  : GuidanceWorker::Where::AtMapPoint;
  command.label = event.label;
  command.category =
      topology::nodeCategoryFromName(event.category).value_or(topology::NodeCategory::Other);
  command.notes = event.notes;
  command.map_point = {event.x, event.y};
  requestNode(std::move(command));
}

void Engine::setFollow(bool engaged) {
  sensors::CuratorEvent said;
  said.kind = engaged ? sensors::CuratorEvent::Kind::Follow : sensors::CuratorEvent::Kind::StopFollowing;
  journalCuratorEvent(std::move(said));
  tracking_.setFollow(engaged);
}

void Engine::selectFollowTarget(int id) {
  sensors::CuratorEvent said;
  said.kind = sensors::CuratorEvent::Kind::SelectTarget;
  said.target_id = id;
  journalCuratorEvent(std::move(said));
  tracking_.selectTarget(id);
}

void Engine::requestNode(GuidanceWorker::Command command) {
  sensors::CuratorEvent said;
  using Where = GuidanceWorker::Where;
  said.kind = command.where == Where::Here    ? sensors::CuratorEvent::Kind::NodeHere
              : command.where == Where::There ? sensors::CuratorEvent::Kind::NodeThere
                                              : sensors::CuratorEvent::Kind::NodeAtMapPoint;
  said.label = command.label;
  said.category = topology::nodeCategoryName(command.category);
  said.notes = command.notes;
  said.x = command.map_point.x();
  said.y = command.map_point.y();
  journalCuratorEvent(std::move(said));
  guidance_.request(std::move(command));
}

void Engine::quitGuidance() {
  sensors::CuratorEvent said;
  said.kind = sensors::CuratorEvent::Kind::Quit;
  journalCuratorEvent(std::move(said));
  guidance_.quit();
  guidance_ended_ = true;
  optimiseMapNow();
  // The guidance is over: the robot stops following her (and stands, not waiting for her).
  tracking_.setFollow(false);
}

void Engine::setEmergencyStop(bool engaged) {
  sensors::CuratorEvent said;
  said.kind = engaged ? sensors::CuratorEvent::Kind::EmergencyStop
                      : sensors::CuratorEvent::Kind::ReleaseEmergencyStop;
  journalCuratorEvent(std::move(said));
  emergency_stop_ = engaged;
  tracking_.setEmergencyStop(engaged);
  if (!engaged) return;
  std::lock_guard lock(control_mutex_);
  teleop_linear_ = teleop_angular_ = 0.0;
  last_command_ = governor_.stopNow(last_command_.timestamp);
  // Straight from the caller's thread: an emergency stop must not wait for the next scan.
  if (command_listener_) command_listener_(last_command_);
}

void Engine::publisherLoop() {
  threads::setCurrentThreadRole(threads::Role::Mapping, "cic-snapshots");
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.snapshot_rate_hz));
  auto next = Clock::now() + period;
  while (running_) {
    {
      std::unique_lock lock(publisher_mutex_);
      publisher_wake_.wait_until(lock, next, [this] { return !running_.load(); });
    }
    if (!running_) break;
    publish();
    next += period;
    if (next < Clock::now()) next = Clock::now() + period;  // fell behind: do not burst
  }
}

EngineStats Engine::stats() const {
  EngineStats s;
  {
    std::lock_guard lock(latest_mutex_);
    s.topics = {{"laser", scan_rate_.count(), scan_rate_.rateHz()},
                {"odometry", odometry_rate_.count(), odometry_rate_.rateHz()},
                {"camera", camera_rate_.count(), camera_rate_.rateHz()},
                {"ground_truth", ground_truth_rate_.count(), ground_truth_rate_.rateHz()},
                {"other", other_rate_.count(), other_rate_.rateHz()}};
    s.messages = messages_;
    s.invalid_messages = invalid_messages_;
  }
  s.queues = {{"mapping", mapping_queue_.size(), mapping_queue_.capacity(), mapping_queue_.pushed(),
               mapping_queue_.dropped()},
              {"tracking", tracking_queue_.size(), tracking_queue_.capacity(),
               tracking_queue_.pushed(), tracking_queue_.dropped()}};
  s.wall_seconds = std::chrono::duration<double>(Clock::now() - start_wall_).count();
  return s;
}

void Engine::publish() {
  auto snap = std::make_shared<Snapshot>();
  snap->stats = stats();
  {
    std::lock_guard lock(latest_mutex_);
    snap->source_time = source_time_;
    snap->scan = latest_scan_;
    snap->camera = latest_camera_;
    snap->odometry = latest_odometry_;
    snap->ground_truth = latest_ground_truth_;
    snap->inclination = latest_inclination_;
  }
  {
    std::lock_guard lock(mapping_mutex_);
    snap->odometry_pose = odometry_map_.latestPose();
    snap->trajectory = odometry_map_.trajectory().view();
    snap->map_points = odometry_map_.points().view();
    if (slam_) snap->slam = slam_->view();
    snap->topology = guidance_.view();
  }
  {
    std::lock_guard lock(control_mutex_);
    snap->command = last_command_;
    snap->completion = completion_;
  }
  snap->people = tracking_.latestFrame();
  snap->follow = tracking_.followStatus();
  SnapshotPtr published;
  {
    std::lock_guard lock(snapshot_mutex_);
    snap->sequence = ++sequence_;
    snapshot_ = snap;
    published = snapshot_;
  }
  std::lock_guard lock(listener_mutex_);
  if (snapshot_listener_) snapshot_listener_(published);
}

SnapshotPtr Engine::latestSnapshot() const {
  std::lock_guard lock(snapshot_mutex_);
  return snapshot_;
}

std::shared_ptr<const sensors::LaserScan> Engine::latestScan() const {
  std::lock_guard lock(latest_mutex_);
  return latest_scan_;
}

std::shared_ptr<const sensors::SonarRing> Engine::latestSonar() const {
  std::lock_guard lock(latest_mutex_);
  return latest_sonar_;
}

}  // namespace cicerone::pipeline
