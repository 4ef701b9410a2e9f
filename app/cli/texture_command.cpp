// cicerone-cli texture: the session's walls textured from its camera images by the direct
// method (core/texturing), with coverage, and optionally a 3D model wearing the textures.
#include <QCommandLineParser>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <variant>

#include "app/cli/commands.h"
#include "app/cli/session_results_cli.h"
#include "core/export/model_export.h"
#include "core/geometry/angle.h"
#include "core/export/session_frames.h"
#include "core/texturing/texture_files.h"
#include "core/texturing/texture_plan.h"

namespace cicerone::cli {

int runTexture(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Textures the session's walls from its camera images (the direct method: each image "
      "rectified onto the wall faces through its pose, blended with feathering and exposure "
      "compensation). Writes one PNG per wall face, coverage.png and textures.json into DIR.");
  parser.addHelpOption();
  parser.addOption({"session", "The session file (*.cicerone).", "file"});
  parser.addOption({"out", "The folder to write into.", "dir"});
  parser.addOption({"resolution", "Millimetres per texture pixel on the wall (default 2).", "mm", "2"});
  parser.addOption({"min-step", "Metres the camera moves between two images used (default 0.1).", "m", "0.1"});
  parser.addOption({"model", "Also write a 3D model with the textures (.glb, .obj, ...).", "file"});
  parser.addOption({"rebuild", "Rebuild the map from the journal first, when the cache is older."});
  parser.process(args);
  if (!parser.isSet("session") || !parser.isSet("out")) {
    std::fprintf(stderr, "texture: --session FILE and --out DIR are required\n");
    return 2;
  }
  bool ok_resolution = false, ok_step = false;
  const double mm = parser.value("resolution").toDouble(&ok_resolution);
  const double min_step = parser.value("min-step").toDouble(&ok_step);
  if (!ok_resolution || !(mm > 0.1 && mm < 1000.0) || !ok_step || min_step < 0.0) {
    std::fprintf(stderr, "texture: --resolution must be in (0.1, 1000) mm and --min-step >= 0\n");
    return 2;
  }
  const std::string session = parser.value("session").toStdString(), out = parser.value("out").toStdString();
  auto results = sessionResults(session, parser.isSet("rebuild"), "texture");
  if (!results) {
    std::fprintf(stderr, "texture: %s\n", results.error().message.c_str());
    return 1;
  }
  if (results->plan.walls.empty()) {
    std::fprintf(stderr, "texture: %s has no floor plan yet (cicerone-cli floorplan --session %s)\n",
                 session.c_str(), session.c_str());
    return 1;
  }
  int in_journal = 0;
  const auto t0 = std::chrono::steady_clock::now();
  // The plan's own trajectory when it came from the offline re-optimisation (floorplan
  // --session): the images then lie on the plan as well as SLAM can put them.
  const bool refined = !results->refined_trajectory.empty();
  std::printf("poses:            %s\n", refined ? "the offline re-optimisation the floor plan came from"
                                               : "the live map's trajectory");
  auto loaded = exporting::posedFramesFromSession(session, refined ? results->refined_trajectory : results->trajectory,
                                                  {min_step, 0.1});
  if (!loaded) {
    std::fprintf(stderr, "texture: %s\n", loaded.error().message.c_str());
    return 1;
  }
  in_journal = loaded->images_in_journal;
  if (loaded->undecodable > 0)
    std::fprintf(stderr, "texture: %s: %d camera images could not be decoded (skipped)\n", session.c_str(),
                 loaded->undecodable);
  const auto* frames = &loaded->frames;
  std::printf("images:           %zu of %d used (posed by the trajectory, one per %.2f m)\n", frames->size(),
              in_journal, min_step);
  texturing::TexturingOptions options;
  options.metres_per_pixel = mm / 1000.0;
  const auto faces = texturing::texturePlan(results->plan, *frames, options);
  if (auto s = texturing::writeTextureSet(out, faces, results->plan); !s) {
    std::fprintf(stderr, "texture: %s\n", s.error().message.c_str());
    return 1;
  }
  double seen = 0.0, textured = 0.0;
  for (const auto& f : faces) {
    seen += f.seen_area;
    textured += f.textured_area;
    std::printf("  %-22s %-14s %5zu images  coverage %5.1f %%  NCC %s", texturing::faceFileStem(f).c_str(),
                f.method.c_str(), f.frames.size(), 100.0 * f.coverage,
                f.quality_pairs > 0 ? std::to_string(f.quality).substr(0, 5).c_str() : "-");
    // Each way of placing the images that was tried, by the misregistration of its images.
    for (const auto& c : f.candidates) {
      if (std::isfinite(c.misregistration))
        std::printf("  %s %.1f mm", c.method.c_str(), 1e3 * c.misregistration);
      else
        std::printf("  %s -", c.method.c_str());
    }
    std::printf("\n");
  }
  std::printf("faces:            %zu textured of %zu walls; %.1f of %.1f m2 seen textured (%.1f %%)\n", faces.size(),
              results->plan.walls.size(), textured, seen, seen > 0 ? 100.0 * textured / seen : 100.0);
  if (parser.isSet("model")) {
    exporting::ModelOptions model;
    for (const auto& [wall, face] : texturing::bestFacePerWall(faces)) {
      auto png = texturing::encodePng(*face, model.scene.max_texture_size);
      if (!png) {
        std::fprintf(stderr, "texture: %s\n", png.error().message.c_str());
        return 1;
      }
      model.scene.wall_textures[wall] = {std::move(png->png), png->width, png->height};
    }
    const std::string path = parser.value("model").toStdString();
    const auto dot = path.find_last_of('.');
    auto format = exporting::modelFormatFromName(dot == std::string::npos ? "" : path.substr(dot + 1));
    if (!format) {
      std::fprintf(stderr, "texture: --model: %s\n", format.error().message.c_str());
      return 2;
    }
    if (auto s = exporting::writeModel(*results, *format, path, model); !s) {
      std::fprintf(stderr, "texture: %s\n", s.error().message.c_str());
      return 1;
    }
    std::printf("model:            %s (%zu walls textured)\n", path.c_str(), model.scene.wall_textures.size());
  }
  std::printf("written:          %s/textures.json in %.1f s\n", out.c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}

}  // namespace cicerone::cli
