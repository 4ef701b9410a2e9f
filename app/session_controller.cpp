#include "app/session_controller.h"

#include "app/curator_script.h"
#include "core/common/log.h"
#include "core/pipeline/engine.h"
#include "core/export/session_cache.h"
#include "core/pipeline/session_recorder.h"
#include "core/slam/slam_map_view.h"
#include "drivers/log_playback_source.h"
#include "drivers/session_playback_source.h"
#include "drivers/simulator_source.h"

namespace cicerone::app {

SessionController::SessionController(QObject* parent) : QObject(parent) {
  // 40 Hz: smooth enough for a live scan, and every repaint of a window that holds an OpenGL
  // widget is composed by OpenGL, which costs on a software renderer.
  fast_timer_.setInterval(25);
  connect(&fast_timer_, &QTimer::timeout, this, &SessionController::pollFastPath);
  // A crash loses the journal's last second and the cache's last few: reopening shows this
  // cache at once, and rebuilds from the journal only what is newer.
  cache_timer_.setInterval(5000);
  connect(&cache_timer_, &QTimer::timeout, this, &SessionController::cacheResults);
}

SessionController::~SessionController() { close(); }

QString SessionController::openSimulator(const QString& world_name,
                                         const sim::SimulatorOptions& options,
                                         const QString& record_path) {
  auto world = drivers::loadWorldByName(world_name.toStdString());
  if (!world) return QString::fromStdString(world.error().message);
  std::unique_ptr<pipeline::SessionRecorder> recorder;
  if (!record_path.isEmpty()) {
    std::string title = world->name + (options.tour.empty() ? "" : ", tour " + options.tour);
    auto made = pipeline::SessionRecorder::create(record_path.toStdString(),
                                                  {{"title", title}, {"source", "simulator"}});
    if (!made) return QString::fromStdString(made.error().message);
    recorder = std::move(made.value());
  }
  close();
  world_ = world.value();
  auto source = std::make_unique<drivers::SimulatorSource>(std::move(world.value()), options);
  auto* simulator = source.get();
  installSource(std::move(source), std::move(recorder));
  simulator_ = simulator;
  return {};
}

QString SessionController::openLog(const QString& path) {
  auto source = drivers::LogPlaybackSource::open(path.toStdString());
  if (!source) return QString::fromStdString(source.error().message);
  for (const auto& issue : (*source)->issues()) log::warning(issue.toString());
  close();
  installSource(std::move(source.value()));
  return {};
}

QString SessionController::openSessionReplay(const QString& path) {
  auto source = drivers::SessionPlaybackSource::open(path.toStdString());
  if (!source) return QString::fromStdString(source.error().message);
  close();
  installSource(std::move(source.value()));
  return {};
}

QString SessionController::saveSessionAs(const QString& path) {
  if (!recorder_) return tr("no session is being recorded");
  if (auto s = recorder_->saveAs(path.toStdString()); !s) return QString::fromStdString(s.error().message);
  return {};
}

void SessionController::cacheResults() {
  if (!recorder_ || !engine_ || caching_) return;
  const auto snapshot = engine_->latestSnapshot();
  if (!snapshot || !snapshot->slam) return;
  if (cache_thread_.joinable()) cache_thread_.join();  // finished: caching_ is false
  caching_ = true;
  // What the journal held before the snapshot: the cache never claims records it has not seen.
  const std::int64_t covered = recorder_->store().lastSeq();
  // The robot's map, not her edits: they are kept apart in the session, on top of it.
  const auto computed = engine_->computedTopology();
  // Its own connection: SQLite connections are not shared between threads here.
  cache_thread_ = std::thread([this, snapshot, computed, covered, path = recorder_->path()] {
    auto results = exporting::resultsFromSlam(*snapshot->slam);
    if (computed) results.topology = *computed;
    auto store = io::SessionStore::open(path);
    if (!store) {
      log::warning(store.error().message);
    } else if (auto s = exporting::saveResults(**store, results, covered); !s) {
      log::warning(s.error().message);
    }
    caching_ = false;
  });
}

void SessionController::installSource(std::unique_ptr<drivers::DataSource> source,
                                      std::unique_ptr<pipeline::SessionRecorder> recorder) {
  simulator_ = nullptr;
  recorder_ = std::move(recorder);
  pipeline::EngineOptions options;
  // A live session never stalls its source; a log waits for the engine and loses nothing.
  options.mapping_overflow = world_ ? pipeline::OverflowPolicy::DropOldest : pipeline::OverflowPolicy::Block;
  options.slam_enabled = true;  // every session maps: simulator and log playback alike
  engine_ = std::make_unique<pipeline::Engine>(options);
  if (recorder_) engine_->setJournal(recorder_->journal());
  source_ = std::move(source);
  auto* src = source_.get();
  engine_->setCommandListener([src](const sensors::VelocityCommand& c) { src->sendCommand(c); });
  engine_->setSnapshotListener([this](pipeline::SnapshotPtr snap) {
    {
      std::lock_guard lock(pending_mutex_);
      pending_snapshot_ = std::move(snap);
    }
    // Picked up by the GUI's next tick (pollFastPath): a slow GUI skips snapshots instead of
    // piling them up, and all views change in the same tick, so the window is composed once.
  });
  engine_->start();
  started_ = false;
  emit sourceChanged();
  emit runStateChanged();
}

void SessionController::close() {
  fast_timer_.stop();
  cache_timer_.stop();
  if (source_) source_->stop();
  if (engine_) {
    engine_->setSnapshotListener(nullptr);
    engine_->stop();
  }
  if (cache_thread_.joinable()) cache_thread_.join();
  caching_ = false;
  if (recorder_ && engine_) {
    // The last word on the map before the file is closed, covering the whole journal.
    recorder_->flush();
    cacheResults();
    if (cache_thread_.joinable()) cache_thread_.join();
  }
  source_.reset();
  engine_.reset();
  recorder_.reset();
  review_computed_.reset();
  review_shown_.reset();
  review_edits_.clear();
  world_.reset();
  started_ = false;
  last_scan_.reset();
  last_people_.reset();
  last_follow_ = {};
}

QString SessionController::sourceName() const {
  return source_ ? QString::fromStdString(source_->name()) : tr("no source");
}

void SessionController::start() {
  if (!source_) return;
  if (!started_) {
    started_ = true;
    source_->start([engine = engine_.get()](sensors::Message&& m) { engine->push(std::move(m)); });
    fast_timer_.start();
    if (recorder_) cache_timer_.start();
  }
  source_->setPaused(false);
  emit runStateChanged();
}

void SessionController::setPaused(bool paused) {
  if (!source_) return;
  if (!started_) start();
  source_->setPaused(paused);
  emit runStateChanged();
}

void SessionController::stepOnce() {
  if (!source_) return;
  if (!started_) {
    source_->setPaused(true);
    start();
    source_->setPaused(true);
  }
  source_->stepOnce();
  emit runStateChanged();
}

void SessionController::setSpeed(double factor) {
  if (source_) source_->setSpeed(factor);
  emit runStateChanged();
}

bool SessionController::isRunning() const { return source_ && source_->status().running; }
bool SessionController::isPaused() const { return source_ && source_->status().paused; }
double SessionController::speed() const { return source_ ? source_->status().speed : 1.0; }

void SessionController::setTeleop(double forward, double turn) {
  teleop_forward_ = forward;
  teleop_turn_ = turn;
  if (engine_) engine_->setTeleop(forward * kTeleopLinear, turn * kTeleopAngular);
}

void SessionController::setEmergencyStop(bool engaged) {
  if (engine_) engine_->setEmergencyStop(engaged);
  emit runStateChanged();
}

void SessionController::setFollow(bool engaged) {
  if (engine_) engine_->setFollow(engaged);
}

void SessionController::selectFollowTarget(int id) {
  if (engine_) engine_->selectFollowTarget(id);
}

void SessionController::requestNode(const pipeline::GuidanceWorker::Command& command) {
  if (engine_) engine_->requestNode(command);
}

void SessionController::quitGuidance() {
  if (engine_) engine_->quitGuidance();
  emit guidanceEnded();
}

bool SessionController::optimiseMapNow() {
  if (!engine_) return false;
  engine_->optimiseMapNow();
  return true;
}

void SessionController::startCompletion() {
  if (engine_) engine_->startCompletion();
}

void SessionController::stopCompletion() {
  if (engine_) engine_->stopCompletion();
}

void SessionController::setReviewTopology(topology::HybridMap computed) {
  review_computed_ = std::make_shared<const topology::HybridMap>(std::move(computed));
  review_shown_ = std::make_shared<const topology::HybridMap>(topology::withEdits(*review_computed_, review_edits_));
  emit topologyChanged(review_shown_);
}

std::shared_ptr<const topology::HybridMap> SessionController::computedTopology() const {
  if (engine_) return engine_->computedTopology();
  return review_computed_;
}

void SessionController::setTopologyEdits(std::vector<topology::TopologyEdit> edits) {
  if (!engine_) {
    review_edits_ = std::move(edits);
    if (!review_computed_) return;
    review_shown_ = std::make_shared<const topology::HybridMap>(topology::withEdits(*review_computed_, review_edits_));
    emit topologyChanged(review_shown_);
    return;
  }
  engine_->setTopologyEdits(std::move(edits));
  emit topologyChanged(engine_->topology());
}

std::shared_ptr<const topology::HybridMap> SessionController::topology() const {
  if (engine_) return engine_->topology();
  return review_shown_;
}

people::FollowStatus SessionController::followStatus() const {
  return engine_ ? engine_->followStatus() : people::FollowStatus{};
}

bool SessionController::emergencyStopEngaged() const {
  return engine_ && engine_->emergencyStopEngaged();
}

pipeline::SnapshotPtr SessionController::latestSnapshot() const {
  return engine_ ? engine_->latestSnapshot() : nullptr;
}

unsigned long long SessionController::sourceErrors() const {
  return source_ ? source_->status().errors : 0;
}

void SessionController::deliverSnapshot() {
  pipeline::SnapshotPtr snap;
  {
    std::lock_guard lock(pending_mutex_);
    snap = std::move(pending_snapshot_);
  }
  if (snap) emit snapshotReady(snap);
}

void SessionController::pollFastPath() {
  if (!engine_) return;
  deliverSnapshot();
  auto scan = engine_->latestScan();
  if (scan && scan != last_scan_) {
    last_scan_ = scan;
    emit scanReady(scan);
  }
  // People and the follow state at the lidar view's pace: they are what the curator watches.
  auto people = engine_->latestPeople();
  if (people && people != last_people_) {
    last_people_ = people;
    emit peopleReady(people);
  }
  auto sonar = engine_->latestSonar();
  if (sonar && sonar != last_sonar_) {
    last_sonar_ = sonar;
    emit sonarReady(sonar);
  }
  const people::FollowStatus follow = engine_->followStatus();
  if (follow.state != last_follow_.state || follow.target_id != last_follow_.target_id ||
      follow.distance != last_follow_.distance || follow.clearance != last_follow_.clearance ||
      follow.backing_off != last_follow_.backing_off) {
    last_follow_ = follow;
    emit followStatusChanged(follow);
  }
  if (simulator_ && scripted_curator_) {
    sensors::GroundTruth truth;
    for (const auto& c : simulator_->takeCuratorCommands(&truth)) {
      app_cli::sayToEngine(c, *engine_, &truth);
      if (c.kind == sim::CuratorCommand::Kind::Quit) emit guidanceEnded();
      if (c.kind == sim::CuratorCommand::Kind::Follow)
        emit guidanceMessage(tr("The curator came back for the robot: FOLLOW again."));
      else if (!c.label.empty())
        emit guidanceMessage(tr("The curator: a node for “%1”.").arg(QString::fromStdString(c.label)));
    }
  }
  for (const auto& m : engine_->takeGuidanceMessages()) emit guidanceMessage(QString::fromStdString(m));
  // Held controls are repeated: the engine treats a request it stops hearing as "let go".
  if (teleop_forward_ != 0.0 || teleop_turn_ != 0.0)
    engine_->setTeleop(teleop_forward_ * kTeleopLinear, teleop_turn_ * kTeleopAngular);
}

}  // namespace cicerone::app
