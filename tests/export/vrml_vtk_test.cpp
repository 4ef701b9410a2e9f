#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVRMLImporter.h>

#include "../core/export/model_fixtures.h"
#include "core/export/model_export.h"

using namespace cicerone::exporting;

// VTK's VRML 97 importer is the independent reader: it parses the whole file with its own VRML
// grammar and makes one actor per Shape. No window is opened (nothing is rendered).
TEST(ModelVrml, VtkImportsEveryShapeWhereItBelongs) {
  const std::string path = fixtures::scratchDir("wrl_vtk") + "/room.wrl";
  const auto status = writeModel(fixtures::smallRoom(), ModelFormat::Vrml, path);
  ASSERT_TRUE(status) << status.error().message;

  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkVRMLImporter> importer;
  importer->SetFileName(path.c_str());
  importer->SetRenderWindow(window);
  importer->Update();

  // 5 walls, the floor, 2 U-node and 1 R-node markers, the trajectory.
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), fixtures::kWalls + 5);
  // The whole model in VRML's y-up axes: the floor spans the map (-0.25 .. 4.25 east,
  // -0.25 .. 3.25 north, so z from -3.25 to 0.25), the walls rise to 2.5 m.
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  EXPECT_NEAR(bounds[0], -0.25, 1e-3);
  EXPECT_NEAR(bounds[1], 4.25, 1e-3);
  EXPECT_NEAR(bounds[2], 0.0, 1e-3);
  EXPECT_NEAR(bounds[3], fixtures::kWallHeight, 1e-3);
  EXPECT_NEAR(bounds[4], -3.25, 1e-3);
  EXPECT_NEAR(bounds[5], 0.25, 1e-3);
  // DEF names are kept: the importer hands out the objects they name.
  EXPECT_NE(importer->GetVRMLDEFObject("wall_4"), nullptr);
}
