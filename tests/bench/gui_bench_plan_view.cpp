// How long the window takes to show a floor-plan edit: the edit list applied to a 200-wall plan
// (corners and openings derived again), the map canvas item and the 3D model rebuilt, and the
// next VTK frame rendered. Issue #6 asks for under 100 ms.
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/default/tests/bench/bench_gui_plan_view
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "app/floor_plan_controller.h"
#include "app/main_window.h"
#include "core/modeling/floor_plan.h"
#include "widgets/model_view.h"
#include "widgets/vtk_widget.h"

using namespace cicerone;

namespace {

/// A building of 200 walls: 50 rooms of 4 x 3 m in a 10 x 5 grid, each with its four walls.
modeling::FloorPlan building() {
  modeling::FloorPlan plan;
  int id = 1;
  for (int row = 0; row < 5; ++row)
    for (int col = 0; col < 10; ++col) {
      const double x0 = 4.2 * col, y0 = 3.2 * row, x1 = x0 + 4.0, y1 = y0 + 3.0;
      const Eigen::Vector2d c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
      for (int s = 0; s < 4; ++s) {
        modeling::Wall w;
        w.id = id++;
        w.a = c[s];
        w.b = c[(s + 1) % 4];
        w.support = 200;
        w.confidence = 0.9;
        plan.walls.push_back(w);
      }
    }
  modeling::deriveTopology(plan);
  return plan;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  widgets::VtkWidget::setDefaultSurfaceFormat();
  QApplication qapp(argc, argv);
  app::MainWindow window;
  window.resize(1600, 1000);
  window.show();
  QEventLoop settle;
  QTimer::singleShot(1500, &settle, &QEventLoop::quit);
  settle.exec();

  app::FloorPlanController* plan = window.floorPlan();
  widgets::ModelView* model = window.modelView();
  plan->setComputedPlan(building());
  model->resetCamera();
  std::printf("plan: %zu walls, %zu corners, %zu quads in 3D; 3D view %dx%d px\n",
              plan->plan().walls.size(), plan->plan().corners.size(), model->planQuads(),
              model->width(), model->height());

  constexpr int kEdits = 60;
  std::vector<double> refresh_ms, frame_ms, total_ms;
  for (int k = 0; k < kEdits + 5; ++k) {
    // Alternately a corner drag and a height change, on walls all over the building.
    const int wall = 1 + (k * 37) % 200;
    const auto* w = plan->plan().findWall(wall);
    if (!w) continue;
    const modeling::PlanEdit e =
        k % 2 == 0 ? modeling::PlanEdit(modeling::edit::MoveEndpoint{
                         wall, modeling::WallEnd::A, w->a + Eigen::Vector2d(0.05, 0.03), true})
                   : modeling::PlanEdit(modeling::edit::SetHeight{wall, w->height + 0.1});
    QEventLoop wait;
    QObject::connect(model->vtkWidget(), &widgets::VtkWidget::frameRendered, &wait,
                     &QEventLoop::quit);
    QTimer::singleShot(2000, &wait, &QEventLoop::quit);
    const int frames = model->framesRendered();
    QElapsedTimer t;
    t.start();
    plan->edit(e);
    const double refreshed = t.nsecsElapsed() / 1e6;
    if (model->framesRendered() == frames) wait.exec();
    const double total = t.nsecsElapsed() / 1e6;
    if (k < 5) continue;  // warm-up: first frames compile shaders
    refresh_ms.push_back(plan->lastRefreshMilliseconds());
    frame_ms.push_back(model->vtkWidget()->lastFrameMilliseconds());
    total_ms.push_back(total);
    (void)refreshed;
  }
  std::printf("edits: %zu (corner drags and height changes), %zu edits in the list at the end\n",
              total_ms.size(), plan->edits().size());
  std::printf(
      "apply edits + rebuild 2D item + rebuild 3D:  median %.2f ms, p95 %.2f ms, max %.2f ms\n",
      percentile(refresh_ms, 0.5), percentile(refresh_ms, 0.95), percentile(refresh_ms, 1.0));
  std::printf(
      "VTK render of the frame:                      median %.2f ms, p95 %.2f ms, max %.2f ms\n",
      percentile(frame_ms, 0.5), percentile(frame_ms, 0.95), percentile(frame_ms, 1.0));
  std::printf(
      "edit to the new frame rendered (total):       median %.2f ms, p95 %.2f ms, max %.2f ms\n",
      percentile(total_ms, 0.5), percentile(total_ms, 0.95), percentile(total_ms, 1.0));
  return percentile(total_ms, 0.95) < 100.0 ? 0 : 1;
}
