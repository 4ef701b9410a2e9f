#include "app/floor_plan_controller.h"

#include <QAction>
#include <QElapsedTimer>
#include <QMenu>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>
#include <QUndoStack>
#include <variant>

#include "app/floor_plan_job.h"
#include "app/plan_edit_command.h"
#include "core/modeling/id_reconciliation.h"
#include "core/sim/world.h"
#include "core/slam/slam_map_view.h"
#include "widgets/floor_plan_item.h"
#include "widgets/map_canvas.h"
#include "widgets/model_view.h"
#include "widgets/wall_inspector.h"

namespace cicerone::app {

namespace edit = modeling::edit;

FloorPlanController::FloorPlanController(Views views, QObject* parent)
    : QObject(parent), v_(views), job_(new FloorPlanJob(this)) {
  extract_action_ = new QAction(tr("E&xtract floor plan"), this);
  extract_action_->setObjectName("extractFloorPlanAction");
  extract_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
  extract_action_->setToolTip(
      tr("Walls, corners and doors from the SLAM map, in the background; "
         "your corrections are kept"));
  connect(extract_action_, &QAction::triggered, this, [this] { extract(); });
  cancel_action_ = new QAction(tr("&Cancel extraction"), this);
  cancel_action_->setEnabled(false);
  connect(cancel_action_, &QAction::triggered, this, &FloorPlanController::cancel);
  draw_action_ = new QAction(tr("&Draw wall"), this);
  draw_action_->setObjectName("drawWallAction");
  draw_action_->setCheckable(true);
  draw_action_->setToolTip(tr("Press, drag and release on the map to draw a missing wall"));
  connect(draw_action_, &QAction::toggled, this, [this](bool on) {
    v_.canvas->floorPlanItem()->setTool(on ? widgets::FloorPlanItem::Tool::DrawWall
                                           : widgets::FloorPlanItem::Tool::Select);
  });
  delete_action_ = new QAction(tr("D&elete selected wall"), this);
  delete_action_->setShortcut(QKeySequence::Delete);
  connect(delete_action_, &QAction::triggered, this, [this] {
    if (plan_.findWall(selected_)) edit(edit::DeleteWall{selected_});
  });
  show_action_ = new QAction(tr("Show floor &plan"), this);
  show_action_->setCheckable(true);
  show_action_->setChecked(true);
  connect(show_action_, &QAction::toggled, this, [this](bool on) {
    v_.canvas->setLayerVisible(widgets::MapCanvas::Layer::FloorPlan, on);
  });

  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(220);
  progress_->setObjectName("floorPlanProgress");
  cancel_button_ = new QToolButton;
  cancel_button_->setDefaultAction(cancel_action_);
  cancel_button_->setText(tr("Cancel"));
  v_.status->addPermanentWidget(progress_);
  v_.status->addPermanentWidget(cancel_button_);
  progress_->hide();
  cancel_button_->hide();

  connect(job_, &FloorPlanJob::progress, this, &FloorPlanController::showProgress);
  connect(job_, &FloorPlanJob::finished, this, &FloorPlanController::onFinished);
  connect(job_, &FloorPlanJob::cancelled, this, [this] {
    showProgress(-1, {});
    v_.status->showMessage(tr("Floor plan extraction cancelled."), 5000);
  });

  auto* item = v_.canvas->floorPlanItem();
  connect(item, &widgets::FloorPlanItem::wallSelected, this, &FloorPlanController::selectWall);
  connect(item, &widgets::FloorPlanItem::editRequested, this, &FloorPlanController::edit);
  connect(v_.model, &widgets::ModelView::wallPicked, this, &FloorPlanController::selectWall);
  connect(v_.inspector, &widgets::WallInspector::heightEdited, this, [this](int wall, double h) {
    edit(edit::SetHeight{wall, h});
  });
  connect(v_.inspector, &widgets::WallInspector::deleteRequested, this,
          [this](int wall) { edit(edit::DeleteWall{wall}); });
}

FloorPlanController::~FloorPlanController() = default;

void FloorPlanController::addActions(QMenu* menu) {
  menu->addAction(extract_action_);
  menu->addAction(cancel_action_);
  menu->addSeparator();
  menu->addAction(draw_action_);
  menu->addAction(delete_action_);
  menu->addSeparator();
  menu->addAction(show_action_);
}

bool FloorPlanController::isExtracting() const { return job_->isRunning(); }

void FloorPlanController::setSnapshot(const pipeline::SnapshotPtr& snapshot) {
  latest_ = snapshot;
  // The 3D path is cheap to build but each change costs a frame: about once a second.
  if (!snapshot || !snapshot->slam || !v_.model->isVisible()) return;
  if (path_timer_.isValid() && path_timer_.elapsed() < 1000) return;
  path_timer_.start();
  v_.model->setPath(snapshot->slam->trajectory, snapshot->topology);
}

void FloorPlanController::reset(const sim::World* world) {
  job_->cancel();
  latest_.reset();
  computed_ = {};
  plan_trajectory_.clear();
  edits_.clear();
  has_plan_ = false;
  selected_ = 0;
  v_.model->setMapToWorld(world ? world->robot_start : geometry::Pose2());
  v_.model->setPath({}, nullptr);
  path_timer_.invalidate();
  refresh();
}

bool FloorPlanController::extract(const QString& journal) {
  if (job_->isRunning()) return false;
  if (!latest_ || !latest_->slam || latest_->slam->trajectory.empty()) {
    v_.status->showMessage(tr("No SLAM map yet: start a session and let the robot map first."),
                           6000);
    return false;
  }
  if (!job_->start(latest_, {}, {}, journal)) return false;
  cancel_action_->setEnabled(true);
  extract_action_->setEnabled(false);
  showProgress(0, tr("Extracting the floor plan"));
  return true;
}

void FloorPlanController::cancel() { job_->cancel(); }

void FloorPlanController::showProgress(int percent, const QString& stage) {
  const bool running = percent >= 0 && percent < 100;
  progress_->setVisible(running);
  cancel_button_->setVisible(running);
  cancel_action_->setEnabled(running);
  extract_action_->setEnabled(!running);
  if (!running) return;
  progress_->setValue(percent);
  progress_->setFormat(stage + QStringLiteral(" %p%"));
}

void FloorPlanController::onFinished(const modeling::FloorPlan& plan,
                                     const modeling::ExtractionReport& report,
                                     const std::vector<exporting::TrajectoryPose>& trajectory) {
  showProgress(-1, {});
  const int kept = setComputedPlan(plan, trajectory);
  std::vector<modeling::SkippedEdit> skipped;
  modeling::applyEdits(computed_, edits_, &skipped);
  QString message = tr("Floor plan: %1 walls, %2 corners, %3 openings in %4 s.")
                        .arg(plan_.walls.size())
                        .arg(plan_.corners.size())
                        .arg(plan_.openings.size())
                        .arg(report.seconds, 0, 'f', 2);
  if (kept > 0 || !edits_.empty())
    message += QLatin1Char(' ') + tr("%1 walls kept their ids; %2 of your %3 corrections apply.")
                                      .arg(kept)
                                      .arg(int(edits_.size() - skipped.size()))
                                      .arg(edits_.size());
  // A plan asked of the journal but made from the live map says why, or the reason is lost.
  if (!job_->fallbackReason().isEmpty())
    message += QLatin1Char(' ') + tr("From the live map: %1.").arg(job_->fallbackReason());
  v_.status->showMessage(message, 10000);
  emit extractionFinished(int(plan_.walls.size()));
}

int FloorPlanController::setComputedPlan(modeling::FloorPlan plan, std::vector<exporting::TrajectoryPose> trajectory) {
  int kept = 0;
  if (has_plan_) kept = modeling::reconcileIds(computed_, plan);
  computed_ = std::move(plan);
  plan_trajectory_ = std::move(trajectory);
  has_plan_ = true;
  refresh();
  return kept;
}

void FloorPlanController::edit(modeling::PlanEdit e) {
  if (!has_plan_) return;
  // New walls get ids from the edit range, above every id the edits made so far.
  const int next = modeling::nextEditId(edits_);
  if (auto* s = std::get_if<edit::SplitWall>(&e); s && s->first_id == 0) {
    s->first_id = next;
    s->second_id = next + 1;
  }
  if (auto* a = std::get_if<edit::AddWall>(&e); a && a->id == 0) a->id = next;
  if (auto* h = std::get_if<edit::SetHeight>(&e)) {
    const auto* w = plan_.findWall(h->wall);
    if (!w || std::abs(w->height - h->height) < 1e-9) return;
  }
  const QString text = describeEdit(e);
  v_.undo->push(new PlanEditCommand(
      &edits_, e, [this] { refresh(); }, text));
  // The wall she made or worked on stays selected; a deleted or merged-away one cannot.
  if (const auto* a = std::get_if<edit::AddWall>(&e))
    selectWall(a->id);
  else if (const auto* s = std::get_if<edit::SplitWall>(&e))
    selectWall(s->first_id);
  else if (!plan_.findWall(selected_))
    selectWall(0);
}

void FloorPlanController::selectWall(int id) {
  if (!plan_.findWall(id)) id = 0;
  const bool changed = id != selected_;
  selected_ = id;
  v_.canvas->floorPlanItem()->setSelectedWall(id);
  v_.model->setSelectedWall(id);
  v_.inspector->setWall(plan_.findWall(id));
  if (changed) emit wallSelected(id);
}

void FloorPlanController::refresh() {
  QElapsedTimer t;
  t.start();
  plan_ = has_plan_ ? modeling::applyEdits(computed_, edits_) : modeling::FloorPlan{};
  v_.canvas->floorPlanItem()->setPlan(plan_);
  v_.model->setFloorPlan(plan_);
  const int was_selected = selected_;
  if (!plan_.findWall(selected_)) selected_ = 0;
  v_.canvas->floorPlanItem()->setSelectedWall(selected_);
  v_.model->setSelectedWall(selected_);
  v_.inspector->setWall(plan_.findWall(selected_));
  last_refresh_ms_ = t.nsecsElapsed() / 1e6;
  emit planChanged();
  if (selected_ != was_selected) emit wallSelected(selected_);
}

QString FloorPlanController::describeEdit(const modeling::PlanEdit& e) const {
  return std::visit(
      [](const auto& x) -> QString {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, edit::MoveEndpoint>)
          return x.with_connected ? tr("Move a corner of wall %1").arg(x.wall)
                                  : tr("Move an end of wall %1").arg(x.wall);
        else if constexpr (std::is_same_v<T, edit::SplitWall>)
          return tr("Split wall %1").arg(x.wall);
        else if constexpr (std::is_same_v<T, edit::MergeWalls>)
          return tr("Merge walls %1 and %2").arg(x.first).arg(x.second);
        else if constexpr (std::is_same_v<T, edit::DeleteWall>)
          return tr("Delete wall %1").arg(x.wall);
        else if constexpr (std::is_same_v<T, edit::AddWall>)
          return tr("Draw wall %1").arg(x.id);
        else
          return tr("Set the height of wall %1 to %2 m").arg(x.wall).arg(x.height, 0, 'f', 2);
      },
      e);
}

}  // namespace cicerone::app
