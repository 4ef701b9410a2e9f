#pragma once

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <optional>
#include <memory>

#include "core/export/curator_edits.h"
#include "core/export/session_results.h"

class QMainWindow;
class QMenu;
class QProgressBar;
class QToolButton;

namespace cicerone::io {
class SessionStore;
}

namespace cicerone::pipeline {
struct RebuiltSession;
}

namespace cicerone::app {

class SessionController;
class SessionRebuildJob;

/// The session files of the File menu: New, Open, Save As, recent sessions, replay, exports and
/// the exhibition package; the curator's layout kept in the session; a reopened session's map
/// shown at once from its cache and rebuilt from the journal in the background when the cache
/// is older (after a crash).
class SessionFiles : public QObject {
  Q_OBJECT
 public:
  /// `results` gives what the session has produced as the curator sees it now (her edits in).
  /// `history` gives the window's undo stack as the session keeps it.
  SessionFiles(QMainWindow* window, SessionController* session,
               std::function<exporting::SessionResults()> results,
               std::function<exporting::CuratorHistory()> history);
  ~SessionFiles() override;

  void addActions(QMenu* file_menu);
  /// The map view (zoom and centre) as bytes, kept with the layout, and put back.
  void setViewState(std::function<QByteArray()> get, std::function<void(const QByteArray&)> put) {
    get_view_ = std::move(get);
    put_view_ = std::move(put);
  }
  /// Where sessions are recorded when the curator has not named a file: an automatic name in
  /// the user's data folder, so that a crash never loses an unnamed session.
  static QString automaticSessionPath();
  QStringList recentSessions() const;

  /// Opens a session for review: the cached map at once, the layout restored, a rebuild from
  /// the journal if the cache is older. False (and a message) if the file cannot be opened.
  bool openSession(const QString& path);
  /// The reviewed session's results (empty until a session is opened).
  const exporting::SessionResults* reviewed() const { return reviewed_ ? &*reviewed_ : nullptr; }
  QString reviewedPath() const { return reviewed_path_; }
  /// The session file whose camera images texture the walls (the one recorded, else the one
  /// reviewed; empty if none). The journal is not flushed: what it holds is at most a quarter
  /// of a second old.
  QString sessionPathForTexturing() const;
  /// Writes the current results in one format ("glb", "obj", "ply", "ply-points", "x3d", "wrl").
  QString exportTo(const QString& format, const QString& path);
  QString exhibitTo(const QString& dir);
  /// Keeps the window layout in the session being recorded or reviewed.
  void saveLayout();
  /// Keeps the undo history (call at every change of the undo stack), so reopening keeps it.
  void saveHistory();
  /// Keeps the floor plan as extracted (her edits are kept apart, in the history).
  /// `trajectory`: the re-optimised trajectory it came from (empty: the live map's).
  void saveComputedPlan(const modeling::FloorPlan& plan, const std::vector<exporting::TrajectoryPose>& trajectory);

 signals:
  /// New results to show (a reopened session's cache, then its rebuild).
  void resultsReady(std::shared_ptr<const cicerone::exporting::SessionResults> results);
  /// The curator asked for a new recorded session in this file.
  void newSessionRequested(const QString& path);
  /// A reopened session's undo history, to be put back on the window's undo stack.
  void historyReady(const cicerone::exporting::CuratorHistory& history);
  void message(const QString& text);
  /// A session's window layout was put back (the window may need to mend it).
  void layoutRestored();

 private:
  void remember(const QString& path);
  void rebuildMenu();
  void restoreLayout(const QString& path);
  void onRebuilt(const std::shared_ptr<const pipeline::RebuiltSession>& rebuilt);
  exporting::SessionResults currentResults() const;
  /// Runs `write` on the session in use: the recorder's store, or the reviewed file's.
  void withStore(const std::function<void(io::SessionStore&)>& write);

  QMainWindow* window_;
  SessionController* session_;
  std::function<exporting::SessionResults()> results_;
  std::function<exporting::CuratorHistory()> history_;
  std::function<QByteArray()> get_view_;
  std::function<void(const QByteArray&)> put_view_;
  bool restoring_ = false;  ///< while the history is put back: not saved again
  SessionRebuildJob* rebuild_;
  QMenu* recent_menu_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
  std::optional<exporting::SessionResults> reviewed_;
  QString reviewed_path_;
};

}  // namespace cicerone::app
