#include "app/wall_texture_controller.h"

#include <QAction>
#include <QMenu>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

#include "app/texture_job.h"
#include "core/geometry/segment.h"
#include "widgets/map_canvas.h"
#include "widgets/model_view.h"
#include "widgets/wall_mosaic_panel.h"
#include "widgets/textured_walls_layer.h"

namespace cicerone::app {

WallTextureController::WallTextureController(Views views, Source source, QObject* parent)
    : QObject(parent), v_(views), source_(std::move(source)), job_(new TextureJob(this)) {
  start_action_ = new QAction(tr("&Texture the walls"), this);
  start_action_->setToolTip(tr("Lay the camera's images on the floor plan's walls (3D view), and "
                               "mark on the map where a wall has no texture yet"));
  connect(start_action_, &QAction::triggered, this, &WallTextureController::start);
  cancel_action_ = new QAction(tr("Cancel texturing"), this);
  cancel_action_->setEnabled(false);
  connect(cancel_action_, &QAction::triggered, this, &WallTextureController::cancel);
  show_action_ = new QAction(tr("Show wall textures"), this);
  show_action_->setCheckable(true);
  show_action_->setChecked(true);
  connect(show_action_, &QAction::toggled, this, [this](bool on) {
    v_.model->setWallTexturesVisible(on);
    v_.canvas->setLayerVisible(widgets::MapCanvas::Layer::MissingTexture, on);
  });

  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(220);
  progress_->setObjectName("textureProgress");
  progress_->setFormat(tr("Texturing the walls %p%"));
  cancel_button_ = new QToolButton;
  cancel_button_->setDefaultAction(cancel_action_);
  cancel_button_->setText(tr("Cancel"));
  v_.status->addPermanentWidget(progress_);
  v_.status->addPermanentWidget(cancel_button_);
  progress_->hide();
  cancel_button_->hide();

  connect(job_, &TextureJob::progress, this, &WallTextureController::showProgress);
  connect(job_, &TextureJob::finished, this, &WallTextureController::onFinished);
  connect(job_, &TextureJob::cancelled, this, [this] {
    showProgress(-1);
    v_.status->showMessage(tr("Wall texturing cancelled."), 5000);
  });
  connect(job_, &TextureJob::failed, this, [this](const QString& why) {
    showProgress(-1);
    v_.status->showMessage(tr("Wall texturing failed: %1").arg(why), 15000);
  });
}

WallTextureController::~WallTextureController() = default;

void WallTextureController::addActions(QMenu* menu) {
  menu->addAction(start_action_);
  menu->addAction(cancel_action_);
  menu->addAction(show_action_);
}

bool WallTextureController::isRunning() const { return job_->isRunning(); }

void WallTextureController::cancel() { job_->cancel(); }

void WallTextureController::reset() {
  job_->cancel();
  last_.reset();
  v_.model->setWallTextures({});
  v_.canvas->setMissingTexture({});
  if (v_.mosaic) v_.mosaic->setTextures(nullptr);
}

bool WallTextureController::start() {
  if (job_->isRunning()) return false;
  const QString path = source_.session_path();
  if (path.isEmpty()) {
    v_.status->showMessage(tr("The walls are textured from a recorded session's images: record or "
                              "open a session first."), 10000);
    return false;
  }
  modeling::FloorPlan plan = source_.plan();
  if (plan.walls.empty()) {
    v_.status->showMessage(tr("Extract the floor plan first: its walls are what is textured."), 10000);
    return false;
  }
  if (!job_->start(path, std::move(plan), source_.trajectory())) return false;
  showProgress(0);
  return true;
}

void WallTextureController::showProgress(int percent) {
  const bool running = percent >= 0 && percent < 100;
  progress_->setVisible(running);
  cancel_button_->setVisible(running);
  cancel_action_->setEnabled(running);
  start_action_->setEnabled(!running);
  if (running) progress_->setValue(percent);
}

void WallTextureController::onFinished(const std::shared_ptr<const TexturedWalls>& walls) {
  showProgress(-1);
  last_ = walls;
  std::vector<widgets::WallFaceImage> faces;
  double seen = 0.0, textured = 0.0;
  for (const auto& f : walls->faces) {
    // The images stay with the result (shared, no copy), which this controller keeps.
    faces.push_back({f.wall_id, f.side == texturing::FaceSide::Left,
                     std::shared_ptr<const sensors::RgbImage>(walls, &f.image)});
    seen += f.seen_area;
    textured += f.textured_area;
  }
  v_.model->setWallTextures(faces);
  if (v_.mosaic) v_.mosaic->setTextures(std::shared_ptr<const std::vector<texturing::FaceTexture>>(walls, &walls->faces));
  std::vector<geometry::Segment2> missing;
  for (const auto& r : walls->untextured) missing.push_back({r.from, r.to});
  v_.canvas->setMissingTexture(missing);
  v_.status->showMessage(tr("Walls textured: %1 faces from %2 images, %3 % of what the camera saw; %4 "
                            "stretches (orange on the map) still need the camera. %5 s.")
                             .arg(walls->faces.size())
                             .arg(walls->images_used)
                             .arg(seen > 0 ? 100.0 * textured / seen : 100.0, 0, 'f', 1)
                             .arg(missing.size())
                             .arg(walls->seconds, 0, 'f', 1),
                         20000);
  emit texturingFinished(int(walls->faces.size()));
}

}  // namespace cicerone::app
