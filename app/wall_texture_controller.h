#pragma once

#include <QObject>
#include <functional>
#include <memory>

#include <vector>

#include "core/export/session_results.h"
#include "core/modeling/floor_plan.h"

class QAction;
class QMenu;
class QProgressBar;
class QStatusBar;
class QToolButton;

namespace cicerone::widgets {
class MapCanvas;
class ModelView;
class WallMosaicPanel;
}  // namespace cicerone::widgets

namespace cicerone::app {

class TextureJob;
struct TexturedWalls;

/// The camera textures of the session's walls in the window: runs the texturing job on the
/// session's images and the plan as the curator sees it, shows the textured faces in the 3D
/// view and the stretches still without texture on the map ("drive along here again").
class WallTextureController : public QObject {
  Q_OBJECT
 public:
  struct Views {
    widgets::MapCanvas* canvas = nullptr;
    widgets::ModelView* model = nullptr;
    QStatusBar* status = nullptr;
    widgets::WallMosaicPanel* mosaic = nullptr;  ///< optional
  };
  struct Source {
    std::function<QString()> session_path;  ///< empty: no session to read
    std::function<modeling::FloorPlan()> plan;  ///< as the curator sees it, her edits in
    std::function<std::vector<exporting::TrajectoryPose>()> trajectory;  ///< poses the images
  };
  WallTextureController(Views views, Source source, QObject* parent);
  ~WallTextureController() override;

  /// Model menu: texture the walls, cancel, show the textures.
  void addActions(QMenu* menu);
  /// Starts a run; false (and a message in the status bar) when one runs already, or there is
  /// no session or no floor plan yet.
  bool start();
  void cancel();
  bool isRunning() const;
  /// A new session: no textures.
  void reset();
  const TexturedWalls* last() const { return last_.get(); }

 signals:
  void texturingFinished(int faces);

 private:
  void showProgress(int percent);
  void onFinished(const std::shared_ptr<const TexturedWalls>& walls);

  Views v_;
  Source source_;
  TextureJob* job_;
  std::shared_ptr<const TexturedWalls> last_;
  QAction* start_action_ = nullptr;
  QAction* cancel_action_ = nullptr;
  QAction* show_action_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_button_ = nullptr;
};

}  // namespace cicerone::app
