#include <gtest/gtest.h>

#include "core/export/exhibit_package.h"
#include "core/export/model_export.h"
#include "model_fixtures.h"

using namespace cicerone::exporting;

TEST(ModelExport, FailuresNameThePath) {
  const std::string bad = "/nonexistent-dir/room";
  for (ModelFormat f : {ModelFormat::Glb, ModelFormat::Obj, ModelFormat::Ply,
                        ModelFormat::PlyPointCloud, ModelFormat::X3d, ModelFormat::Vrml}) {
    const std::string path = bad + modelFormatExtension(f);
    const auto status = writeModel(fixtures::smallRoom(), f, path);
    ASSERT_FALSE(status) << modelFormatName(f);
    EXPECT_NE(status.error().message.find(path), std::string::npos) << status.error().message;
  }
}

TEST(ModelExport, AnEmptySessionHasNothingToWrite) {
  const std::string dir = fixtures::scratchDir("empty");
  auto status = writeModel(SessionResults{}, ModelFormat::PlyPointCloud, dir + "/e.ply");
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("no map and no walls"), std::string::npos);
  status = writeModel(SessionResults{}, ModelFormat::Obj, dir + "/e.obj");
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("no geometry"), std::string::npos);
}

TEST(ModelExport, FormatNamesRoundTrip) {
  for (ModelFormat f : {ModelFormat::Glb, ModelFormat::Obj, ModelFormat::Ply,
                        ModelFormat::PlyPointCloud, ModelFormat::X3d, ModelFormat::Vrml}) {
    const auto parsed = modelFormatFromName(modelFormatName(f));
    ASSERT_TRUE(parsed);
    EXPECT_EQ(*parsed, f);
  }
  EXPECT_EQ(*modelFormatFromName("vrml"), ModelFormat::Vrml);
  const auto bad = modelFormatFromName("fbx");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("fbx"), std::string::npos);
}

TEST(ExhibitPackage, MissingViewerIsAClearError) {
  ExhibitOptions options;
  options.viewer_dir = "/nonexistent-viewer";
  const auto status =
      writeExhibitPackage(fixtures::smallRoom(), fixtures::scratchDir("no_viewer"), options);
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("/nonexistent-viewer/viewer.bundle.js"), std::string::npos)
      << status.error().message;
}

TEST(ExhibitPackage, Base64) {
  EXPECT_EQ(base64({}), "");
  EXPECT_EQ(base64({'f'}), "Zg==");
  EXPECT_EQ(base64({'f', 'o'}), "Zm8=");
  EXPECT_EQ(base64({'f', 'o', 'o'}), "Zm9v");
  EXPECT_EQ(base64({'f', 'o', 'o', 'b', 'a', 'r'}), "Zm9vYmFy");
  EXPECT_EQ(base64({0xff, 0xfe}), "//4=");
}
