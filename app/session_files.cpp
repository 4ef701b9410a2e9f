#include "app/session_files.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolButton>

#include "app/session_controller.h"
#include "app/session_rebuild_job.h"
#include "core/export/exhibit_package.h"
#include "core/export/model_export.h"
#include "core/export/session_cache.h"
#include "core/io/session_store.h"
#include "core/export/export_2d.h"
#include "core/modeling/plan_json.h"
#include "core/pipeline/session_recorder.h"

namespace cicerone::app {
namespace {

constexpr int kMaxRecent = 8;
const char* kRecentKey = "sessions/recent";
const char* kLayoutKey = "window/state";
const char* kViewKey = "map/view";

std::vector<std::uint8_t> bytesOf(const QByteArray& a) { return {a.begin(), a.end()}; }

}  // namespace

SessionFiles::SessionFiles(QMainWindow* window, SessionController* session,
                           std::function<exporting::SessionResults()> results,
                           std::function<exporting::CuratorHistory()> history)
    : QObject(window), window_(window), session_(session), results_(std::move(results)),
      history_(std::move(history)),
      rebuild_(new SessionRebuildJob(this)) {
  progress_ = new QProgressBar;
  progress_->setObjectName("sessionRebuildProgress");
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(220);
  progress_->setFormat(tr("Rebuilding the map %p%"));
  cancel_ = new QToolButton;
  cancel_->setText(tr("Cancel"));
  window_->statusBar()->addPermanentWidget(progress_);
  window_->statusBar()->addPermanentWidget(cancel_);
  progress_->hide();
  cancel_->hide();
  connect(cancel_, &QToolButton::clicked, rebuild_, &SessionRebuildJob::cancel);
  // A live source replaces a reviewed session.
  connect(session_, &SessionController::sourceChanged, this, [this] {
    rebuild_->cancel();
    reviewed_.reset();
    reviewed_path_.clear();
  });
  connect(rebuild_, &SessionRebuildJob::progress, progress_, &QProgressBar::setValue);
  connect(rebuild_, &SessionRebuildJob::finished, this, &SessionFiles::onRebuilt);
  auto done = [this] {
    progress_->hide();
    cancel_->hide();
  };
  connect(rebuild_, &SessionRebuildJob::failed, this, [this, done](const QString& why) {
    done();
    emit message(tr("Cannot rebuild the map: %1").arg(why));
  });
  connect(rebuild_, &SessionRebuildJob::cancelled, this, [this, done] {
    done();
    emit message(tr("Rebuilding cancelled: the cached map is shown."));
  });
}

SessionFiles::~SessionFiles() = default;

QString SessionFiles::automaticSessionPath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/sessions";
  QDir().mkpath(dir);
  return dir + "/" + QDateTime::currentDateTime().toString("yyyy-MM-dd_HH-mm-ss") + ".cicerone";
}

QStringList SessionFiles::recentSessions() const { return QSettings().value(kRecentKey).toStringList(); }

void SessionFiles::remember(const QString& path) {
  QStringList recent = recentSessions();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxRecent) recent.removeLast();
  QSettings().setValue(kRecentKey, recent);
  rebuildMenu();
}

void SessionFiles::addActions(QMenu* file) {
  const QString filter = tr("Cicerone sessions (*.cicerone)");
  auto* n = file->addAction(tr("&New session…"), QKeySequence::New, this, [this, filter] {
    QString path = QFileDialog::getSaveFileName(window_, tr("Record a new session"), QString(), filter);
    if (path.isEmpty()) return;
    if (!path.endsWith(".cicerone")) path += ".cicerone";
    emit newSessionRequested(path);
    remember(path);
  });
  n->setObjectName("newSessionAction");
  auto* o = file->addAction(tr("Open &session…"), QKeySequence(tr("Ctrl+Shift+O")), this, [this, filter] {
    const QString path = QFileDialog::getOpenFileName(window_, tr("Open a session"), QString(), filter);
    if (!path.isEmpty()) openSession(path);
  });
  o->setObjectName("openSessionAction");
  recent_menu_ = file->addMenu(tr("Recent sessions"));
  rebuildMenu();
  auto* s = file->addAction(tr("Save session &as…"), QKeySequence::SaveAs, this, [this, filter] {
    QString path = QFileDialog::getSaveFileName(window_, tr("Save the session as"), QString(), filter);
    if (path.isEmpty()) return;
    if (!path.endsWith(".cicerone")) path += ".cicerone";
    saveLayout();
    const QString error = session_->saveSessionAs(path);
    if (!error.isEmpty()) return emit message(tr("Cannot save the session: %1").arg(error));
    remember(path);
    emit message(tr("Recording into %1").arg(path));
  });
  s->setObjectName("saveSessionAsAction");
  file->addAction(tr("&Replay a session…"), this, [this, filter] {
    const QString path = QFileDialog::getOpenFileName(window_, tr("Replay a session"), QString(), filter);
    if (path.isEmpty()) return;
    const QString error = session_->openSessionReplay(path);
    if (!error.isEmpty()) return emit message(tr("Cannot replay the session: %1").arg(error));
    session_->start();
  });
  auto* exports = file->addMenu(tr("&Export"));
  const std::pair<const char*, QString> formats[] = {
      {"glb", tr("glTF binary (*.glb)")},      {"obj", tr("OBJ with materials (*.obj)")},
      {"ply", tr("PLY mesh (*.ply)")},         {"ply-points", tr("PLY point cloud (*.ply)")},
      {"x3d", tr("X3D (*.x3d)")},              {"wrl", tr("VRML 97 (*.wrl)")},
      {"svg", tr("Floor plan, SVG (*.svg)")},  {"png", tr("Occupancy map, PNG (*.png)")},
      {"pgm", tr("Occupancy map for ROS, PGM + YAML (*.pgm)")},
      {"json", tr("Topological map, JSON (*.json)")},
      {"graphml", tr("Topological map, GraphML (*.graphml)")},
      {"csv", tr("Trajectory, CSV (*.csv)")}};
  for (const auto& [name, label] : formats) {
    const QString format = QString::fromLatin1(name);
    exports->addAction(label, this, [this, format, label] {
      const QString path = QFileDialog::getSaveFileName(window_, tr("Export"), QString(), label);
      if (path.isEmpty()) return;
      const QString error = exportTo(format, path);
      emit message(error.isEmpty() ? tr("Exported %1").arg(path) : error);
    });
  }
  file->addAction(tr("E&xhibition package…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(window_, tr("Folder for the exhibition package"));
    if (dir.isEmpty()) return;
    const QString error = exhibitTo(dir);
    emit message(error.isEmpty() ? tr("Exhibition package written to %1 (open index.html)").arg(dir) : error);
  });
}

void SessionFiles::rebuildMenu() {
  if (!recent_menu_) return;
  recent_menu_->clear();
  const QStringList recent = recentSessions();
  for (const QString& path : recent)
    recent_menu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openSession(path); })->setToolTip(path);
  recent_menu_->setEnabled(!recent.isEmpty());
}

bool SessionFiles::openSession(const QString& path) {
  auto store = io::SessionStore::open(path.toStdString(), io::SessionStore::Mode::ReadWrite);
  if (!store) {
    emit message(tr("Cannot open the session: %1").arg(QString::fromStdString(store.error().message)));
    return false;
  }
  std::int64_t covered = 0;
  auto cached = exporting::loadResults(**store, &covered);
  const std::int64_t last = (*store)->lastSeq();
  session_->close();  // a reviewed session has no live source
  reviewed_path_ = path;
  reviewed_ = cached ? std::move(cached.value()) : exporting::SessionResults{};
  if (reviewed_->title.empty()) reviewed_->title = QFileInfo(path).completeBaseName().toStdString();
  emit resultsReady(std::make_shared<const exporting::SessionResults>(*reviewed_));
  auto history = (*store)->editHistory(exporting::kUndoLayer);
  auto decoded = history ? exporting::decodeHistory(*history, path.toStdString())
                         : Result<exporting::CuratorHistory>(history.error());
  store->reset();  // the rebuild reads it on a connection of its own
  if (decoded) {
    restoring_ = true;
    emit historyReady(*decoded);
    restoring_ = false;
  } else {
    emit message(tr("The undo history is unreadable and was left out: %1")
                     .arg(QString::fromStdString(decoded.error().message)));
  }
  restoreLayout(path);
  remember(path);
  if (!cached || covered < last) {
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
    rebuild_->start(path);
    emit message(!cached ? tr("The cached map is unreadable; rebuilding it from the journal.")
                         : tr("The cached map is older than the journal (%1 of %2 records); rebuilding.")
                               .arg(covered).arg(last));
  } else {
    emit message(tr("Opened %1").arg(path));
  }
  return true;
}

void SessionFiles::onRebuilt(const std::shared_ptr<const pipeline::RebuiltSession>& rebuilt) {
  progress_->hide();
  cancel_->hide();
  if (!reviewed_) return;
  const modeling::FloorPlan plan = reviewed_->plan;  // the curator's, not the robot's
  reviewed_ = rebuilt->results;
  if (reviewed_->plan.walls.empty()) reviewed_->plan = plan;
  auto store = io::SessionStore::open(reviewed_path_.toStdString());
  if (store) {
    if (auto s = exporting::saveResults(**store, *reviewed_, (*store)->lastSeq()); !s)
      emit message(QString::fromStdString(s.error().message));
  }
  emit resultsReady(std::make_shared<const exporting::SessionResults>(*reviewed_));
  emit message(tr("Map rebuilt from the journal: %1 records, %2 skipped")
                   .arg(rebuilt->records)
                   .arg(rebuilt->issues.size()));
}

void SessionFiles::restoreLayout(const QString& path) {
  auto store = io::SessionStore::open(path.toStdString(), io::SessionStore::Mode::ReadOnly);
  if (!store) return;
  if (auto state = (*store)->uiState(kLayoutKey))
  {
    window_->restoreState(QByteArray(reinterpret_cast<const char*>(state->data()), int(state->size())));
    emit layoutRestored();
  }
  if (auto view = (*store)->uiState(kViewKey); view && put_view_)
    put_view_(QByteArray(reinterpret_cast<const char*>(view->data()), int(view->size())));
}

void SessionFiles::withStore(const std::function<void(io::SessionStore&)>& write) {
  if (!reviewed_ && session_->recorder()) return write(session_->recorder()->store());
  if (!reviewed_) return;
  if (auto store = io::SessionStore::open(reviewed_path_.toStdString())) write(**store);
}

void SessionFiles::saveLayout() {
  withStore([this](io::SessionStore& store) {
    if (auto s = store.setUiState(kLayoutKey, bytesOf(window_->saveState())); !s)
      emit message(QString::fromStdString(s.error().message));
    if (get_view_) store.setUiState(kViewKey, bytesOf(get_view_()));
  });
}

void SessionFiles::saveHistory() {
  if (restoring_) return;
  const io::EditHistory stored = exporting::encodeHistory(history_());
  withStore([this, &stored](io::SessionStore& store) {
    if (auto s = store.setEditHistory(exporting::kUndoLayer, stored); !s)
      emit message(QString::fromStdString(s.error().message));
  });
}

void SessionFiles::saveComputedPlan(const modeling::FloorPlan& plan,
                                    const std::vector<exporting::TrajectoryPose>& trajectory) {
  if (reviewed_) {
    reviewed_->plan = plan;
    reviewed_->refined_trajectory = trajectory;
  }
  withStore([this, &plan, &trajectory](io::SessionStore& store) {
    if (auto s = exporting::saveComputedPlan(store, plan, trajectory, store.lastSeq()); !s)
      emit message(QString::fromStdString(s.error().message));
  });
}

QString SessionFiles::sessionPathForTexturing() const {
  if (session_->recorder()) return QString::fromStdString(session_->recorder()->path());
  return reviewed_ ? reviewed_path_ : QString();
}

exporting::SessionResults SessionFiles::currentResults() const {
  exporting::SessionResults now = results_();  // the map and plan with her edits, as shown
  if (!reviewed_) return now;
  exporting::SessionResults out = *reviewed_;  // a reviewed session's map comes from its file
  out.topology = std::move(now.topology);
  out.plan = std::move(now.plan);
  return out;
}

QString SessionFiles::exportTo(const QString& format, const QString& path) {
  const auto results = currentResults();
  if (const auto flat = exporting::format2dFromName(format.toStdString())) {
    if (auto s = exporting::writeExport2d(results, *flat, path.toStdString()); !s)
      return QString::fromStdString(s.error().message);
    return {};
  }
  auto model = exporting::modelFormatFromName(format.toStdString());
  if (!model) return QString::fromStdString(model.error().message);
  if (auto s = exporting::writeModel(results, *model, path.toStdString()); !s)
    return QString::fromStdString(s.error().message);
  return {};
}

QString SessionFiles::exhibitTo(const QString& dir) {
  const auto results = currentResults();
  exporting::ExhibitOptions options;
  options.plan_svg = exporting::sessionFloorPlanSvg(results);
  if (auto s = exporting::writeExhibitPackage(results, dir.toStdString(), options); !s)
    return QString::fromStdString(s.error().message);
  return {};
}

}  // namespace cicerone::app
