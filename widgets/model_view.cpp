#include "widgets/model_view.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTerrain.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <QAction>
#include <QToolBar>
#include <QVBoxLayout>
#include <functional>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/modeling/floor_plan.h"
#include "core/geometry/pose2.h"
#include "core/sim/texture.h"
#include "core/sim/world.h"
#include "core/topology/hybrid_map.h"
#include "widgets/plan_model_layer.h"
#include "widgets/textured_walls_layer.h"
#include "widgets/vtk_texture.h"
#include "widgets/vtk_widget.h"

namespace cicerone::widgets {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr int kMaxTextureSide = 2048;  // keeps uploads small; well under GL limits
constexpr double kFloorMargin = 1.0;    // m of floor beyond the walls

// Terrain keeps the z axis up (azimuth about z, elevation); VTK's version has no wheel zoom.
class SiteInteractorStyle : public vtkInteractorStyleTerrain {
 public:
  static SiteInteractorStyle* New();
  vtkTypeMacro(SiteInteractorStyle, vtkInteractorStyleTerrain)

  void OnMouseWheelForward() override { zoom(1.15); }
  void OnMouseWheelBackward() override { zoom(1.0 / 1.15); }

 private:
  void zoom(double factor) {
    const int* pos = this->Interactor->GetEventPosition();
    this->FindPokedRenderer(pos[0], pos[1]);
    if (!this->CurrentRenderer) return;
    this->CurrentRenderer->GetActiveCamera()->Dolly(factor);
    if (this->AutoAdjustCameraClippingRange) this->CurrentRenderer->ResetCameraClippingRange();
    this->Interactor->Render();
  }
};
vtkStandardNewMacro(SiteInteractorStyle);

void setColour(vtkProperty* p, unsigned rgb) {
  p->SetColor(((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0);
}

// One wall segment as a vertical quad from z = 0 to `height`, texture u along the segment.
vtkSmartPointer<vtkPolyData> wallQuad(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                      double height) {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(a.x(), a.y(), 0.0);
  points->InsertNextPoint(b.x(), b.y(), 0.0);
  points->InsertNextPoint(b.x(), b.y(), height);
  points->InsertNextPoint(a.x(), a.y(), height);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  tcoords->SetName("TCoords");
  const float uv[4][2] = {{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}};
  for (const auto& t : uv) tcoords->InsertNextTuple(t);
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, quad);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetPointData()->SetTCoords(tcoords);
  return poly;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyDataMapper* mapper) {
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  return actorFor(mapper);
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  return actorFor(mapper);
}

vtkSmartPointer<vtkActor> obstacleActor(const sim::Obstacle& o) {
  const double h = std::max(o.height, 0.01);
  vtkSmartPointer<vtkActor> actor;
  if (o.kind == sim::Obstacle::Kind::Pillar) {
    vtkNew<vtkCylinderSource> cylinder;  // axis along y: turned upright below
    cylinder->SetRadius(std::max(o.size.x(), 0.01) / 2.0);
    cylinder->SetHeight(h);
    cylinder->SetResolution(32);
    actor = actorFor(cylinder->GetOutputPort());
    actor->RotateX(90.0);
  } else {
    vtkNew<vtkCubeSource> box;
    box->SetXLength(std::max(o.size.x(), 0.01));
    box->SetYLength(std::max(o.size.y(), 0.01));
    box->SetZLength(h);
    actor = actorFor(box->GetOutputPort());
  }
  actor->SetPosition(o.pose.x(), o.pose.y(), h / 2.0);
  actor->RotateWXYZ(o.pose.theta() * kRadToDeg, 0.0, 0.0, 1.0);
  setColour(actor->GetProperty(), sim::sampleMaterial(o.texture, 0.5, 0.5));
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.8);
  return actor;
}

}  // namespace

struct ModelView::Impl {
  VtkWidget* view = nullptr;
  vtkNew<SiteInteractorStyle> style;
  std::unique_ptr<PlanModelLayer> plan;
  std::unique_ptr<TexturedWallsLayer> textured;
  std::unique_ptr<modeling::FloorPlan> last_plan;
  std::vector<WallFaceImage> wall_faces;
  // Picking: a left press and release within a few pixels is a click, not an orbit.
  vtkNew<vtkCallbackCommand> click_observer;
  int press_at[2] = {0, 0};
  std::function<void(int)> picked;
  bool plan_fitted = false;  ///< the camera was fitted to a plan once (no ground truth)
  bool have_world = false;
  QAction* wireframe_action = nullptr;
  QAction* ground_truth_action = nullptr;

  static void onClick(vtkObject* caller, unsigned long event, void* client, void*) {
    auto* self = static_cast<Impl*>(client);
    auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
    const int* p = interactor->GetEventPosition();
    if (event == vtkCommand::LeftButtonPressEvent) {
      self->press_at[0] = p[0];
      self->press_at[1] = p[1];
      return;
    }
    if (std::abs(p[0] - self->press_at[0]) + std::abs(p[1] - self->press_at[1]) > 4) return;
    if (const int id = self->plan->wallAt(p[0], p[1]); id && self->picked) self->picked(id);
  }

  /// Site bounds for the camera: the ground truth's, grown by the plan's.
  void growBoundsByPlan() {
    double b[6];
    if (!plan->bounds(b)) return;
    if (!have_world) std::copy(b, b + 6, bounds);
    for (int i : {0, 2, 4}) bounds[i] = std::min(bounds[i], b[i]);
    for (int i : {1, 3, 5}) bounds[i] = std::max(bounds[i], b[i]);
  }
  std::vector<vtkSmartPointer<vtkProp3D>> ground_truth;
  vtkSmartPointer<vtkAssembly> robot;
  bool ground_truth_visible = true;
  bool robot_visible = true;
  bool robot_pose_known = false;
  geometry::Pose2 last_robot_pose;
  double pixels_per_metre = 64.0;
  double bounds[6] = {-5.0, 5.0, -5.0, 5.0, 0.0, 3.0};  // of the site, for resetCamera

  void sceneChanged() {
    view->renderer()->ResetCameraClippingRange();
    view->requestRender();
  }

  vtkSmartPointer<vtkAssembly> makeRobot() {
    // A body with a cone pointing along the robot's x axis (forward).
    vtkNew<vtkCylinderSource> body_source;
    body_source->SetRadius(0.25);
    body_source->SetHeight(0.3);
    body_source->SetResolution(24);
    auto body = actorFor(body_source->GetOutputPort());
    body->RotateX(90.0);
    body->SetPosition(0.0, 0.0, 0.15);
    setColour(body->GetProperty(), 0xe07020);

    vtkNew<vtkConeSource> nose_source;
    nose_source->SetDirection(1.0, 0.0, 0.0);
    nose_source->SetHeight(0.35);
    nose_source->SetRadius(0.12);
    nose_source->SetResolution(24);
    auto nose = actorFor(nose_source->GetOutputPort());
    nose->SetPosition(0.3, 0.0, 0.3);
    setColour(nose->GetProperty(), 0xffd040);

    auto assembly = vtkSmartPointer<vtkAssembly>::New();
    assembly->AddPart(body);
    assembly->AddPart(nose);
    assembly->PickableOff();
    return assembly;
  }
};

ModelView::ModelView(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  impl_->view = new VtkWidget(this);
  layout->addWidget(impl_->view);

  vtkRenderer* renderer = impl_->view->renderer();
  renderer->SetBackground(0.11, 0.12, 0.15);
  impl_->view->interactor()->SetInteractorStyle(impl_->style);

  impl_->robot = impl_->makeRobot();
  impl_->robot->VisibilityOff();
  renderer->AddActor(impl_->robot);
  impl_->plan = std::make_unique<PlanModelLayer>(renderer);
  impl_->textured = std::make_unique<TexturedWallsLayer>(renderer, impl_->plan->mapToWorldTransform());
  impl_->picked = [this](int id) { emit wallPicked(id); };
  impl_->click_observer->SetCallback(&Impl::onClick);
  impl_->click_observer->SetClientData(impl_.get());
  // Passive: called even while the style holds the mouse focus (between press and release).
  impl_->click_observer->PassiveObserverOn();
  impl_->view->interactor()->AddObserver(vtkCommand::LeftButtonPressEvent, impl_->click_observer);
  impl_->view->interactor()->AddObserver(vtkCommand::LeftButtonReleaseEvent, impl_->click_observer);

  auto* bar = new QToolBar(this);
  bar->setObjectName("modelToolBar");
  bar->setIconSize(QSize(16, 16));
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  impl_->wireframe_action = bar->addAction(tr("Wireframe"));
  impl_->wireframe_action->setObjectName("modelWireframe");
  impl_->wireframe_action->setCheckable(true);
  impl_->wireframe_action->setChecked(true);
  impl_->wireframe_action->setToolTip(tr("The floor plan's walls as outlines (off: solid)"));
  connect(impl_->wireframe_action, &QAction::toggled, this, &ModelView::setPlanWireframe);
  QAction* floor = bar->addAction(tr("Floor and ceiling"));
  floor->setObjectName("modelFloorCeiling");
  floor->setCheckable(true);
  connect(floor, &QAction::toggled, this, &ModelView::setFloorAndCeilingVisible);
  impl_->ground_truth_action = bar->addAction(tr("Ground truth"));
  impl_->ground_truth_action->setObjectName("modelGroundTruth");
  impl_->ground_truth_action->setCheckable(true);
  impl_->ground_truth_action->setChecked(true);
  impl_->ground_truth_action->setToolTip(
      tr("The simulator's true walls, to compare the floor plan with (simulator only)"));
  connect(impl_->ground_truth_action, &QAction::toggled, this, &ModelView::setGroundTruthVisible);
  bar->addSeparator();
  bar->addAction(tr("Top"), this, &ModelView::viewFromTop)->setObjectName("modelTop");
  bar->addAction(tr("Perspective"), this, &ModelView::viewInPerspective)->setObjectName("modelPerspective");
  layout->insertWidget(0, bar);
  resetCamera();
}

ModelView::~ModelView() = default;

void ModelView::setGroundTruthWorld(const sim::World& world) {
  vtkRenderer* renderer = impl_->view->renderer();
  for (const auto& prop : impl_->ground_truth) renderer->RemoveViewProp(prop);
  impl_->ground_truth.clear();

  double max_height = 0.0;
  for (const sim::Wall& wall : world.walls) {
    max_height = std::max(max_height, wall.height);
    for (size_t i = 0; i + 1 < wall.polyline.size(); ++i) {
      const Eigen::Vector2d& a = wall.polyline[i];
      const Eigen::Vector2d& b = wall.polyline[i + 1];
      const double length = (b - a).norm();
      if (length < 1e-6 || wall.height <= 0.0) continue;
      const double ppm = std::min(impl_->pixels_per_metre,
                                  kMaxTextureSide / std::max(length, wall.height));
      const sensors::RgbImage image =
          sim::renderWallSegmentTexture(world, wall, int(i), ppm);
      auto actor = actorFor(wallQuad(a, b, wall.height));
      if (image.width > 0 && image.height > 0 &&
          image.pixels.size() == size_t(image.width) * size_t(image.height) * 3) {
        actor->SetTexture(makeVtkTexture(image));
        actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
      } else {
        setColour(actor->GetProperty(), sim::sampleMaterial(wall.texture, 0.0, 0.0));
      }
      // Mostly ambient: the texture already carries the look, the light only shapes the room.
      actor->GetProperty()->SetAmbient(0.6);
      actor->GetProperty()->SetDiffuse(0.45);
      impl_->ground_truth.push_back(actor);
    }
  }
  for (const sim::Obstacle& obstacle : world.obstacles) {
    max_height = std::max(max_height, obstacle.height);
    impl_->ground_truth.push_back(obstacleActor(obstacle));
  }

  if (!world.walls.empty()) {
    const auto [lo, hi] = world.bounds();
    impl_->bounds[0] = lo.x();
    impl_->bounds[1] = hi.x();
    impl_->bounds[2] = lo.y();
    impl_->bounds[3] = hi.y();
    vtkNew<vtkPlaneSource> floor;
    // Just below z = 0 so that obstacle bottoms never fight with it.
    floor->SetOrigin(lo.x() - kFloorMargin, lo.y() - kFloorMargin, -0.002);
    floor->SetPoint1(hi.x() + kFloorMargin, lo.y() - kFloorMargin, -0.002);
    floor->SetPoint2(lo.x() - kFloorMargin, hi.y() + kFloorMargin, -0.002);
    auto actor = actorFor(floor->GetOutputPort());
    setColour(actor->GetProperty(), 0x8a8378);
    actor->GetProperty()->SetAmbient(0.3);
    actor->GetProperty()->SetDiffuse(0.7);
    impl_->ground_truth.push_back(actor);
  }
  impl_->bounds[4] = 0.0;
  impl_->bounds[5] = std::max(max_height, 0.5);
  impl_->have_world = !world.walls.empty();
  impl_->growBoundsByPlan();

  for (const auto& prop : impl_->ground_truth) {
    prop->SetVisibility(impl_->ground_truth_visible);
    renderer->AddViewProp(prop);
  }
  resetCamera();
}

void ModelView::setGroundTruthVisible(bool visible) {
  if (impl_->ground_truth_visible == visible) return;
  impl_->ground_truth_visible = visible;
  if (impl_->ground_truth_action->isChecked() != visible) impl_->ground_truth_action->setChecked(visible);
  for (const auto& prop : impl_->ground_truth) prop->SetVisibility(visible);
  impl_->sceneChanged();
}

bool ModelView::isGroundTruthVisible() const { return impl_->ground_truth_visible; }

void ModelView::setRobotPose(const geometry::Pose2& pose) {
  // A frame costs 10-20 ms on a software renderer: redraw only for a visible move.
  if (impl_->robot_pose_known && pose.distanceTo(impl_->last_robot_pose) < 0.01 &&
      std::abs(geometry::angleDiff(pose.theta(), impl_->last_robot_pose.theta())) < 0.01)
    return;
  impl_->last_robot_pose = pose;
  impl_->robot->SetPosition(pose.x(), pose.y(), 0.0);
  impl_->robot->SetOrientation(0.0, 0.0, pose.theta() * kRadToDeg);
  impl_->robot_pose_known = true;
  impl_->robot->SetVisibility(impl_->robot_visible);
  impl_->sceneChanged();
}

void ModelView::setRobotVisible(bool visible) {
  impl_->robot_visible = visible;
  impl_->robot->SetVisibility(visible && impl_->robot_pose_known);
  impl_->sceneChanged();
}

void ModelView::resetCamera() {
  impl_->view->renderer()->GetActiveCamera()->ParallelProjectionOff();
  const double* b = impl_->bounds;
  const double cx = (b[0] + b[1]) / 2.0, cy = (b[2] + b[3]) / 2.0;
  const double radius = std::max({b[1] - b[0], b[3] - b[2], 1.0}) / 2.0;
  vtkCamera* camera = impl_->view->renderer()->GetActiveCamera();
  camera->SetFocalPoint(cx, cy, 0.0);
  // From the south, about 50 degrees above the horizon: walls and floor plan both readable.
  camera->SetPosition(cx, cy - 1.2 * radius, 1.4 * radius);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(35.0);
  impl_->view->renderer()->ResetCamera(impl_->bounds);
  camera->Dolly(1.2);  // ResetCamera fits a bounding sphere: too far for a flat site
  impl_->sceneChanged();
}

void ModelView::viewInPerspective() { resetCamera(); }

void ModelView::viewFromTop() {
  const double* b = impl_->bounds;
  const double cx = (b[0] + b[1]) / 2.0, cy = (b[2] + b[3]) / 2.0;
  const double radius = std::max({b[1] - b[0], b[3] - b[2], 1.0}) / 2.0;
  vtkCamera* camera = impl_->view->renderer()->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, 0.0);
  camera->SetPosition(cx, cy, 10.0 * radius + b[5]);
  camera->SetViewUp(0.0, 1.0, 0.0);
  int w = 0, h = 0;
  if (const int* size = impl_->view->renderWindow()->GetSize()) {
    w = size[0];
    h = size[1];
  }
  const double aspect = (w > 0 && h > 0) ? double(w) / h : 1.0;
  // Parallel scale is half the height shown: the site with a 10 % margin, whatever the aspect.
  camera->SetParallelScale(1.1 * std::max((b[3] - b[2]) / 2.0, (b[1] - b[0]) / 2.0 / aspect));
  impl_->sceneChanged();
}

void ModelView::setFloorPlan(const modeling::FloorPlan& plan) {
  impl_->plan->setPlan(plan);
  impl_->last_plan = std::make_unique<modeling::FloorPlan>(plan);
  // A moved wall takes its texture with it; a deleted one drops it.
  if (!impl_->wall_faces.empty()) impl_->textured->setFaces(plan, impl_->wall_faces);
  // Without a ground truth the plan is the site: frame it the first time it appears.
  if (!impl_->plan_fitted && planQuads() > 0) {
    impl_->plan_fitted = true;
    impl_->growBoundsByPlan();
    if (!impl_->have_world) resetCamera();
  }
  impl_->sceneChanged();
}

void ModelView::setWallTextures(const std::vector<WallFaceImage>& faces) {
  impl_->wall_faces = faces;
  impl_->textured->setFaces(impl_->last_plan ? *impl_->last_plan : modeling::FloorPlan{}, faces);
  impl_->sceneChanged();
}

void ModelView::setWallTexturesVisible(bool visible) {
  impl_->textured->setVisible(visible);
  impl_->sceneChanged();
}

std::size_t ModelView::texturedFaces() const { return impl_->textured->faceCount(); }

void ModelView::setSelectedWall(int id) {
  impl_->plan->setSelectedWall(id);
  impl_->sceneChanged();
}

void ModelView::setPlanWireframe(bool wireframe) {
  impl_->plan->setWireframe(wireframe);
  if (impl_->wireframe_action->isChecked() != wireframe) impl_->wireframe_action->setChecked(wireframe);
  impl_->sceneChanged();
}

bool ModelView::isPlanWireframe() const { return impl_->plan->isWireframe(); }

void ModelView::setFloorAndCeilingVisible(bool visible) {
  impl_->plan->setFloorAndCeilingVisible(visible);
  impl_->sceneChanged();
}

void ModelView::setPath(const std::vector<geometry::Pose2>& trajectory,
                        std::shared_ptr<const topology::HybridMap> nodes) {
  impl_->plan->setPath(trajectory, nodes.get());
  impl_->sceneChanged();
}

void ModelView::setMapToWorld(const geometry::Pose2& T_world_map) {
  impl_->plan->setMapToWorld(T_world_map);
  impl_->plan_fitted = false;
  impl_->sceneChanged();
}

std::size_t ModelView::planQuads() const { return impl_->plan->quadCount(); }

int ModelView::wallAt(const QPoint& p) {
  VtkWidget* v = impl_->view;
  const QPoint in_view = v->mapFrom(this, p);
  const double dpr = v->devicePixelRatioF();
  return impl_->plan->wallAt(in_view.x() * dpr, (v->height() - in_view.y()) * dpr - 1.0);
}

std::optional<QPoint> ModelView::wallOnScreen(int id) const {
  const auto c = impl_->plan->wallCentre(id);
  if (!c) return std::nullopt;
  vtkRenderer* r = impl_->view->renderer();
  r->SetWorldPoint(c->x(), c->y(), c->z(), 1.0);
  r->WorldToDisplay();
  const double* d = r->GetDisplayPoint();
  VtkWidget* v = impl_->view;
  const double dpr = v->devicePixelRatioF();
  const QPoint in_view(int(std::lround(d[0] / dpr)), int(std::lround(v->height() - (d[1] + 1.0) / dpr)));
  return v->mapTo(const_cast<ModelView*>(this), in_view);
}

void ModelView::setTexturePixelsPerMetre(double pixels_per_metre) {
  if (pixels_per_metre > 0.0) impl_->pixels_per_metre = pixels_per_metre;
}

int ModelView::framesRendered() const { return impl_->view->framesRendered(); }

VtkWidget* ModelView::vtkWidget() const { return impl_->view; }

}  // namespace cicerone::widgets
