// The whole window on the simulator with a 361-beam laser at 75 Hz and the camera at 10 Hz:
// measures the lidar view's drawing rate and how long the GUI thread is ever kept busy
// (the largest gap between ticks of a 2 ms timer).
#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/main_window.h"
#include "app/session_controller.h"
#include "widgets/lidar_view.h"
#include "widgets/map_canvas.h"
#include "widgets/model_view.h"
#include "widgets/vtk_widget.h"

using namespace cicerone;

namespace {

/// Times every event handled at the top of the event loop and reports the slow ones: which
/// object and which event kept the GUI thread busy.
class TracingApplication : public QApplication {
 public:
  TracingApplication(int& argc, char** argv) : QApplication(argc, argv) { since_start_.start(); }
  double slow_ms = 0.0;  // 0: no tracing

  bool notify(QObject* receiver, QEvent* event) override {
    if (slow_ms <= 0.0 || depth_ > 0) return QApplication::notify(receiver, event);
    ++depth_;
    QElapsedTimer t;
    t.start();
    const int type = event->type();
    // Taken before delivery: the event may delete its receiver (deferred deletes do).
    const QByteArray receiver_class = receiver->metaObject()->className();
    const QString receiver_name = receiver->objectName();
    const bool result = QApplication::notify(receiver, event);
    const double ms = double(t.nsecsElapsed()) / 1e6;
    --depth_;
    if (ms > slow_ms)
      std::printf("slow event at %.2f s: %.1f ms, %s \"%s\", event type %d\n", double(since_start_.nsecsElapsed()) / 1e9, ms,
                  receiver_class.constData(), qPrintable(receiver_name), type);
    return result;
  }

 private:
  int depth_ = 0;
  QElapsedTimer since_start_;
};

}  // namespace

int main(int argc, char** argv) {
  widgets::VtkWidget::setDefaultSurfaceFormat();
  TracingApplication app(argc, argv);
  for (int i = 2; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--trace-slow") app.slow_ms = std::atof(argv[i + 1]);
  QApplication::setOrganizationName("CiceroneBench");
  QSettings().clear();  // the default layout, whatever an earlier run left
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;

  app::MainWindow window;
  window.resize(1500, 950);
  window.show();
  sim::SimulatorOptions options;
  options.lidar = sim::LidarModel::sickLms200(80.0);
  options.lidar.rate_hz = 75.0;
  options.camera.rate_hz = 10.0;
  // Optional switches to find out where the GUI thread's time goes.
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-camera") options.camera.enabled = false;
    if (a == "--no-3d") window.modelView()->parentWidget()->hide();
    if (a == "--no-map") window.mapCanvas()->hide();
  }
  // --log FILE [speed]: replay a log instead (SLAM live on a large map).
  QString log_path;
  double log_speed = 0.0;
  for (int i = 2; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--log") {
      log_path = argv[i + 1];
      if (i + 2 < argc) log_speed = std::atof(argv[i + 2]);
    }
  if (!(log_path.isEmpty() ? window.openSimulator("museum", options) : window.openLog(log_path)))
    return 1;
  if (!log_path.isEmpty()) window.setSpeed(log_speed);
  window.startSession();
  // --drive: the robot drives a slow circle, so the 3D view renders all the time.
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--drive") window.session().setTeleop(0.3, 0.25);

  std::vector<double> gaps_ms;
  QElapsedTimer clock;
  clock.start();
  qint64 last = -1;
  int frames_at_start = 0;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(2);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    if (last >= 0 && now > 2'000'000'000LL) gaps_ms.push_back(double(now - last) / 1e6);
    if (now <= 2'000'000'000LL) frames_at_start = window.lidarView()->framesDrawn();
    last = now;
  });
  probe.start();
  pipeline::SnapshotPtr snap;  // taken before quitting: Qt 6 closes the windows on quit
  QTimer::singleShot(int(seconds * 1000), &app, [&] {
    snap = window.session().latestSnapshot();
    QApplication::quit();
  });
  app.exec();

  const double measured = seconds - 2.0;  // the first 2 s (start-up, shader compile) are left out
  const int frames = window.lidarView()->framesDrawn() - frames_at_start;
  std::sort(gaps_ms.begin(), gaps_ms.end());
  auto pct = [&](double q) { return gaps_ms.empty() ? 0.0 : gaps_ms[size_t(q * double(gaps_ms.size() - 1))]; };
  std::printf("measured %.1f s after a 2 s warm-up\n", measured);
  std::printf("laser: %llu scans delivered in %.1f s of simulated time (%.1f Hz); the view drew %d "
              "distinct scans\n", snap ? snap->stats.topics[0].count : 0ULL,
              snap ? snap->source_time : 0.0, snap ? snap->stats.topics[0].rate_hz : 0.0,
              window.lidarView()->scansReceived());
  std::printf("lidar view: %.1f frames/s\n", frames / measured);
  std::printf("3D view: %d frames in all, last VTK render %.1f ms\n", window.modelView()->framesRendered(),
              window.modelView()->vtkWidget()->lastFrameMilliseconds());
  std::printf("GUI thread gaps (2 ms timer): median %.2f ms, p99 %.2f ms, max %.2f ms\n", pct(0.5),
              pct(0.99), gaps_ms.empty() ? 0.0 : gaps_ms.back());
  return 0;
}
