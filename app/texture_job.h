#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "core/export/session_results.h"
#include "core/modeling/floor_plan.h"
#include "core/texturing/coverage.h"
#include "core/texturing/face_texture.h"

namespace cicerone::app {

/// What a texturing run gives: the faces, the stretches still without texture, and the images.
struct TexturedWalls {
  std::vector<texturing::FaceTexture> faces;
  std::vector<texturing::UntexturedRegion> untextured;
  int images_used = 0;
  int images_in_journal = 0;
  double seconds = 0.0;
};

/// Textures the plan's walls from the session's camera images (the direct method of
/// core/texturing) in a thread of its own, with progress and cancel; the result comes back on
/// the GUI thread. The session file is only read.
class TextureJob : public QObject {
  Q_OBJECT
 public:
  explicit TextureJob(QObject* parent = nullptr);
  ~TextureJob() override;

  /// False if a run is going on.
  bool start(const QString& session_path, modeling::FloorPlan plan,
             std::vector<exporting::TrajectoryPose> trajectory);
  void cancel() { cancel_ = true; }
  bool isRunning() const { return running_; }

 signals:
  void progress(int percent);
  void finished(std::shared_ptr<const cicerone::app::TexturedWalls> walls);
  void failed(const QString& why);
  void cancelled();

 private:
  void run(std::string path, modeling::FloorPlan plan, std::vector<exporting::TrajectoryPose> trajectory);
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;  ///< GUI thread only
};

}  // namespace cicerone::app
