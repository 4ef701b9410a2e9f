#include "widgets/textured_walls_layer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <vtkTransform.h>

#include <map>

#include "core/modeling/floor_plan.h"
#include "core/sensors/camera_frame.h"
#include "widgets/vtk_texture.h"

namespace cicerone::widgets {
namespace {

constexpr double kFaceOffset = 0.01;  // m in front of the wall: no z-fighting with the plain quad

/// The face's quad, wound so that its normal points to the face's side (backface culling then
/// hides it from the other side), texture u from a to b and v from the floor up.
vtkSmartPointer<vtkPolyData> faceQuad(const modeling::Wall& wall, bool left) {
  const Eigen::Vector2d d = wall.direction();
  const Eigen::Vector2d n = left ? Eigen::Vector2d(-d.y(), d.x()) : Eigen::Vector2d(d.y(), -d.x());
  const Eigen::Vector2d a = wall.a + kFaceOffset * n, b = wall.b + kFaceOffset * n;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(a.x(), a.y(), 0.0);
  points->InsertNextPoint(b.x(), b.y(), 0.0);
  points->InsertNextPoint(b.x(), b.y(), wall.height);
  points->InsertNextPoint(a.x(), a.y(), wall.height);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  tcoords->SetName("TCoords");
  const float uv[4][2] = {{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}};
  for (const auto& t : uv) tcoords->InsertNextTuple(t);
  // a0 b0 b1 a1 has its normal to the right of a -> b (d × z); reversed for the left face.
  vtkNew<vtkCellArray> polys;
  const vtkIdType right_quad[4] = {0, 1, 2, 3}, left_quad[4] = {0, 3, 2, 1};
  polys->InsertNextCell(4, left ? left_quad : right_quad);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetPointData()->SetTCoords(tcoords);
  return poly;
}

}  // namespace

struct TexturedWallsLayer::Impl {
  vtkRenderer* renderer;
  vtkTransform* T_world_map;
  std::vector<vtkSmartPointer<vtkActor>> actors;
  /// GPU textures by the image they were made from: a plan edit moves the quads, and scaling
  /// every 2 mm face again on the GUI thread at each edit would take about a second.
  /// (The image is held with its texture, so that its address is not reused while cached.)
  struct Cached {
    std::shared_ptr<const sensors::RgbImage> image;
    vtkSmartPointer<vtkTexture> texture;
  };
  std::map<const sensors::RgbImage*, Cached> textures;
  bool visible = true;
};

TexturedWallsLayer::TexturedWallsLayer(vtkRenderer* renderer, vtkTransform* T_world_map)
    : impl_(std::make_unique<Impl>()) {
  impl_->renderer = renderer;
  impl_->T_world_map = T_world_map;
}

TexturedWallsLayer::~TexturedWallsLayer() {
  for (auto& actor : impl_->actors) impl_->renderer->RemoveActor(actor);
}

void TexturedWallsLayer::setFaces(const modeling::FloorPlan& plan, const std::vector<WallFaceImage>& faces) {
  for (auto& actor : impl_->actors) impl_->renderer->RemoveActor(actor);
  impl_->actors.clear();
  std::map<const sensors::RgbImage*, Impl::Cached> kept;
  for (const auto& face : faces) {
    const modeling::Wall* wall = plan.findWall(face.wall_id);
    if (!wall || !face.image || face.image->width == 0 || face.image->height == 0) continue;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(faceQuad(*wall, face.left_face));
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    auto& cached = kept[face.image.get()];
    if (const auto it = impl_->textures.find(face.image.get()); it != impl_->textures.end()) cached = it->second;
    if (!cached.texture) cached = {face.image, makeVtkTexture(*face.image, kMaxTextureSide)};
    actor->SetTexture(cached.texture);
    actor->SetUserTransform(impl_->T_world_map);
    actor->PickableOff();  // a click goes to the wall underneath
    auto* p = actor->GetProperty();
    p->BackfaceCullingOn();
    // The texture is what the camera saw: show its colours, not a second shading.
    p->LightingOff();
    actor->SetVisibility(impl_->visible);
    impl_->renderer->AddActor(actor);
    impl_->actors.push_back(actor);
  }
  impl_->textures = std::move(kept);  // those of faces no longer shown are let go
}

void TexturedWallsLayer::setVisible(bool visible) {
  impl_->visible = visible;
  for (auto& actor : impl_->actors) actor->SetVisibility(visible);
}

bool TexturedWallsLayer::isVisible() const { return impl_->visible; }

std::size_t TexturedWallsLayer::faceCount() const { return impl_->actors.size(); }

}  // namespace cicerone::widgets
