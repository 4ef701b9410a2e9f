#include "app/texture_job.h"

#include <QMetaObject>
#include <chrono>

#include "app/worker_delivery.h"
#include "core/common/thread_role.h"
#include "core/export/session_frames.h"
#include "core/texturing/texture_plan.h"

namespace cicerone::app {

TextureJob::TextureJob(QObject* parent) : QObject(parent) {}

TextureJob::~TextureJob() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool TextureJob::start(const QString& session_path, modeling::FloorPlan plan,
                       std::vector<exporting::TrajectoryPose> trajectory) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();
  cancel_ = false;
  running_ = true;
  thread_ = std::thread(&TextureJob::run, this, session_path.toStdString(), std::move(plan), std::move(trajectory));
  return true;
}

void TextureJob::run(std::string path, modeling::FloorPlan plan, std::vector<exporting::TrajectoryPose> trajectory) {
  threads::setCurrentThreadRole(threads::Role::Mapping, "cic-texture");
  const auto t0 = std::chrono::steady_clock::now();
  auto report = [this](int percent) {
    QMetaObject::invokeMethod(this, [this, percent] { emit progress(percent); }, Qt::QueuedConnection);
  };
  // Reading the images is the first tenth of the work, texturing the faces the rest.
  auto loaded = exporting::posedFramesFromSession(path, trajectory);
  if (!loaded) {
    const QString why = QString::fromStdString(loaded.error().message);
    return deliverFromWorker(this, running_, [this, why] { emit failed(why); });
  }
  if (cancel_) return deliverFromWorker(this, running_, [this] { emit cancelled(); });
  report(10);
  texturing::TexturingOptions options;
  int last_percent = 10;
  options.progress = [&](double fraction) {
    const int percent = 10 + int(90 * fraction);
    if (percent != last_percent) report(last_percent = percent);
    return !cancel_;
  };
  auto walls = std::make_shared<TexturedWalls>();
  walls->faces = texturing::texturePlan(plan, loaded->frames, options);
  if (cancel_) return deliverFromWorker(this, running_, [this] { emit cancelled(); });
  walls->untextured = texturing::untexturedRegions(walls->faces, plan);
  walls->images_used = int(loaded->frames.size());
  walls->images_in_journal = loaded->images_in_journal;
  walls->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::shared_ptr<const TexturedWalls> result = std::move(walls);
  deliverFromWorker(this, running_, [this, result] { emit finished(result); });
}

}  // namespace cicerone::app
