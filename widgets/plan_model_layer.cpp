#include "widgets/plan_model_layer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>

#include <algorithm>
#include <numbers>

#include "core/geometry/pose2.h"
#include "core/modeling/floor_plan.h"
#include "core/topology/hybrid_map.h"

namespace cicerone::widgets {
namespace {

constexpr double kTrajectoryZ = 0.03;  // m: just above the floor
constexpr double kPinHeight = 1.6;     // m: a U-node's pin, about eye height
constexpr double kRobotNodeZ = 0.25;

struct Part {
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  explicit Part(vtkRenderer* renderer) {
    mapper->SetInputData(data);
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
  }
};

void addQuad(vtkPoints* points, vtkCellArray* polys, const Eigen::Vector2d& a,
             const Eigen::Vector2d& b, double z0, double z1) {
  const vtkIdType first = points->GetNumberOfPoints();
  points->InsertNextPoint(a.x(), a.y(), z0);
  points->InsertNextPoint(b.x(), b.y(), z0);
  points->InsertNextPoint(b.x(), b.y(), z1);
  points->InsertNextPoint(a.x(), a.y(), z1);
  const vtkIdType quad[4] = {first, first + 1, first + 2, first + 3};
  polys->InsertNextCell(4, quad);
}

}  // namespace

struct PlanModelLayer::Impl {
  vtkRenderer* renderer;
  Part walls, selected, floor, ceiling, trajectory, pins, user_nodes, robot_nodes;
  vtkNew<vtkTransform> T_world_map;
  vtkNew<vtkCellPicker> picker;
  std::vector<int> cell_wall;                            ///< wall id of each cell of `walls`
  std::vector<std::pair<int, Eigen::Vector3d>> centres;  ///< map frame
  double map_bounds[6] = {0, 0, 0, 0, 0, 0};
  int selected_id = 0;
  bool wireframe = true;
  bool floor_and_ceiling = false;

  explicit Impl(vtkRenderer* r)
      : renderer(r),
        walls(r),
        selected(r),
        floor(r),
        ceiling(r),
        trajectory(r),
        pins(r),
        user_nodes(r),
        robot_nodes(r) {
    for (Part* p :
         {&walls, &selected, &floor, &ceiling, &trajectory, &pins, &user_nodes, &robot_nodes}) {
      p->actor->SetUserTransform(T_world_map);
      if (p != &walls) p->actor->PickableOff();
    }
    auto* s = selected.actor->GetProperty();
    s->SetColor(1.0, 0.6, 0.0);
    s->SetEdgeColor(1.0, 0.6, 0.0);
    s->EdgeVisibilityOn();
    s->SetLineWidth(4.0);
    s->SetOpacity(0.55);
    s->LightingOff();
    floor.actor->GetProperty()->SetColor(0.55, 0.53, 0.5);
    floor.actor->GetProperty()->SetOpacity(0.45);
    ceiling.actor->GetProperty()->SetColor(0.8, 0.8, 0.85);
    ceiling.actor->GetProperty()->SetOpacity(0.15);
    ceiling.actor->GetProperty()->BackfaceCullingOff();
    auto* t = trajectory.actor->GetProperty();
    t->SetColor(0.2, 0.85, 0.3);
    t->SetLineWidth(2.5);
    t->LightingOff();
    auto* pin = pins.actor->GetProperty();
    pin->SetColor(0.95, 0.3, 0.25);
    pin->SetLineWidth(2.0);
    pin->LightingOff();
    auto* u = user_nodes.actor->GetProperty();
    u->SetColor(0.95, 0.3, 0.25);
    u->SetPointSize(12.0);
    u->RenderPointsAsSpheresOn();
    auto* rn = robot_nodes.actor->GetProperty();
    rn->SetColor(0.35, 0.6, 1.0);
    rn->SetPointSize(7.0);
    rn->RenderPointsAsSpheresOn();
    picker->SetTolerance(0.002);
    picker->PickFromListOn();
    picker->AddPickList(walls.actor);
    applyStyle();
    floor.actor->SetVisibility(false);
    ceiling.actor->SetVisibility(false);
  }

  void applyStyle() {
    auto* p = walls.actor->GetProperty();
    if (wireframe) {
      p->SetRepresentationToWireframe();
      p->SetColor(0.35, 0.85, 1.0);
      p->SetLineWidth(2.0);
      p->LightingOff();
      p->EdgeVisibilityOff();
    } else {
      p->SetRepresentationToSurface();
      p->SetColor(0.86, 0.83, 0.76);
      p->LightingOn();
      p->SetAmbient(0.35);
      p->SetDiffuse(0.7);
      p->EdgeVisibilityOn();
      p->SetEdgeColor(0.25, 0.25, 0.3);
      p->SetLineWidth(1.5);
    }
    // Both faces of a wall are seen from inside and outside the rooms.
    p->BackfaceCullingOff();
  }

  void rebuildSelected(const modeling::FloorPlan* plan_or_null) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    if (plan_or_null)
      if (const auto* w = plan_or_null->findWall(selected_id))
        addQuad(points, polys, w->a, w->b, 0.0, w->height);
    selected.data->SetPoints(points);
    selected.data->SetPolys(polys);
    selected.data->Modified();
  }

  std::optional<modeling::FloorPlan> plan;
};

PlanModelLayer::PlanModelLayer(vtkRenderer* renderer) : impl_(std::make_unique<Impl>(renderer)) {}

PlanModelLayer::~PlanModelLayer() = default;

void PlanModelLayer::setPlan(const modeling::FloorPlan& plan) {
  auto& d = *impl_;
  d.plan = plan;
  vtkNew<vtkPoints> points;
  points->Allocate(vtkIdType(4 * plan.walls.size()));
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> ids;
  ids->SetName("wall_id");
  d.cell_wall.clear();
  d.centres.clear();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  double top = 0.0;
  for (const auto& w : plan.walls) {
    addQuad(points, polys, w.a, w.b, 0.0, w.height);
    ids->InsertNextValue(w.id);
    d.cell_wall.push_back(w.id);
    const Eigen::Vector2d m = 0.5 * (w.a + w.b);
    d.centres.emplace_back(w.id, Eigen::Vector3d(m.x(), m.y(), 0.5 * w.height));
    lo = lo.cwiseMin(w.a).cwiseMin(w.b);
    hi = hi.cwiseMax(w.a).cwiseMax(w.b);
    top = std::max(top, w.height);
  }
  d.walls.data->SetPoints(points);
  d.walls.data->SetPolys(polys);
  d.walls.data->GetCellData()->AddArray(ids);
  d.walls.data->Modified();
  d.rebuildSelected(&*d.plan);

  vtkNew<vtkPoints> floor_points, ceiling_points;
  vtkNew<vtkCellArray> floor_polys, ceiling_polys;
  if (!plan.walls.empty()) {
    const double m = 0.5;  // m beyond the walls
    const Eigen::Vector2d a(lo.x() - m, lo.y() - m), b(hi.x() + m, hi.y() + m);
    const vtkIdType quad[4] = {0, 1, 2, 3};
    for (auto [pts, polys_out, z] : {std::tuple{floor_points.Get(), floor_polys.Get(), -0.005},
                                     std::tuple{ceiling_points.Get(), ceiling_polys.Get(), top}}) {
      pts->InsertNextPoint(a.x(), a.y(), z);
      pts->InsertNextPoint(b.x(), a.y(), z);
      pts->InsertNextPoint(b.x(), b.y(), z);
      pts->InsertNextPoint(a.x(), b.y(), z);
      polys_out->InsertNextCell(4, quad);
    }
    const double mb[6] = {lo.x(), hi.x(), lo.y(), hi.y(), 0.0, top};
    std::copy(mb, mb + 6, d.map_bounds);
  }
  d.floor.data->SetPoints(floor_points);
  d.floor.data->SetPolys(floor_polys);
  d.floor.data->Modified();
  d.ceiling.data->SetPoints(ceiling_points);
  d.ceiling.data->SetPolys(ceiling_polys);
  d.ceiling.data->Modified();
}

void PlanModelLayer::setSelectedWall(int id) {
  impl_->selected_id = id;
  impl_->rebuildSelected(impl_->plan ? &*impl_->plan : nullptr);
}

void PlanModelLayer::setWireframe(bool wireframe) {
  impl_->wireframe = wireframe;
  impl_->applyStyle();
}

bool PlanModelLayer::isWireframe() const { return impl_->wireframe; }

void PlanModelLayer::setFloorAndCeilingVisible(bool visible) {
  impl_->floor_and_ceiling = visible;
  impl_->floor.actor->SetVisibility(visible);
  impl_->ceiling.actor->SetVisibility(visible);
}

bool PlanModelLayer::isFloorAndCeilingVisible() const { return impl_->floor_and_ceiling; }

void PlanModelLayer::setPath(const std::vector<geometry::Pose2>& trajectory,
                             const topology::HybridMap* nodes) {
  auto& d = *impl_;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  if (trajectory.size() >= 2) {
    for (const auto& p : trajectory) points->InsertNextPoint(p.x(), p.y(), kTrajectoryZ);
    lines->InsertNextCell(vtkIdType(trajectory.size()));
    for (vtkIdType i = 0; i < vtkIdType(trajectory.size()); ++i) lines->InsertCellPoint(i);
  }
  d.trajectory.data->SetPoints(points);
  d.trajectory.data->SetLines(lines);
  d.trajectory.data->Modified();

  vtkNew<vtkPoints> pin_points, user_points, robot_points;
  vtkNew<vtkCellArray> pin_lines, user_verts, robot_verts;
  if (nodes) {
    for (const auto& n : nodes->nodes()) {
      if (n.type == topology::NodeType::User) {
        const vtkIdType a = pin_points->InsertNextPoint(n.pose.x(), n.pose.y(), 0.0);
        const vtkIdType b = pin_points->InsertNextPoint(n.pose.x(), n.pose.y(), kPinHeight);
        const vtkIdType line[2] = {a, b};
        pin_lines->InsertNextCell(2, line);
        const vtkIdType v = user_points->InsertNextPoint(n.pose.x(), n.pose.y(), kPinHeight);
        user_verts->InsertNextCell(1, &v);
      } else {
        const vtkIdType v = robot_points->InsertNextPoint(n.pose.x(), n.pose.y(), kRobotNodeZ);
        robot_verts->InsertNextCell(1, &v);
      }
    }
  }
  d.pins.data->SetPoints(pin_points);
  d.pins.data->SetLines(pin_lines);
  d.pins.data->Modified();
  d.user_nodes.data->SetPoints(user_points);
  d.user_nodes.data->SetVerts(user_verts);
  d.user_nodes.data->Modified();
  d.robot_nodes.data->SetPoints(robot_points);
  d.robot_nodes.data->SetVerts(robot_verts);
  d.robot_nodes.data->Modified();
}

vtkTransform* PlanModelLayer::mapToWorldTransform() const { return impl_->T_world_map; }

void PlanModelLayer::setMapToWorld(const geometry::Pose2& T_world_map) {
  auto& t = *impl_->T_world_map;
  t.Identity();
  t.Translate(T_world_map.x(), T_world_map.y(), 0.0);
  t.RotateZ(T_world_map.theta() * 180.0 / std::numbers::pi);
  t.Modified();
}

int PlanModelLayer::wallAt(double display_x, double display_y) {
  auto& d = *impl_;
  if (d.cell_wall.empty()) return 0;
  if (!d.picker->Pick(display_x, display_y, 0.0, d.renderer)) return 0;
  if (d.picker->GetActor() != d.walls.actor.Get()) return 0;
  const vtkIdType cell = d.picker->GetCellId();
  return cell >= 0 && std::size_t(cell) < d.cell_wall.size() ? d.cell_wall[std::size_t(cell)] : 0;
}

std::optional<Eigen::Vector3d> PlanModelLayer::wallCentre(int id) const {
  for (const auto& [wall, c] : impl_->centres)
    if (wall == id) {
      double in[3] = {c.x(), c.y(), c.z()}, out[3];
      impl_->T_world_map->TransformPoint(in, out);
      return Eigen::Vector3d(out[0], out[1], out[2]);
    }
  return std::nullopt;
}

std::size_t PlanModelLayer::quadCount() const {
  return std::size_t(impl_->walls.data->GetNumberOfPolys());
}

bool PlanModelLayer::bounds(double out[6]) const {
  if (impl_->cell_wall.empty()) return false;
  // The map-frame box's corners in the world frame.
  const double* b = impl_->map_bounds;
  out[0] = out[2] = 1e300;
  out[1] = out[3] = -1e300;
  for (double x : {b[0], b[1]})
    for (double y : {b[2], b[3]}) {
      double in[3] = {x, y, 0.0}, w[3];
      impl_->T_world_map->TransformPoint(in, w);
      out[0] = std::min(out[0], w[0]);
      out[1] = std::max(out[1], w[0]);
      out[2] = std::min(out[2], w[1]);
      out[3] = std::max(out[3], w[1]);
    }
  out[4] = b[4];
  out[5] = b[5];
  return true;
}

}  // namespace cicerone::widgets
