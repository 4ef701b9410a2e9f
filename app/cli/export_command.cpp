#include <QCommandLineParser>
#include <chrono>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/session_results_cli.h"
#include "core/export/exhibit_package.h"
#include "core/export/export_2d.h"
#include "core/export/model_export.h"
#include "core/export/session_cache.h"
#include "core/io/session_store.h"
#include "core/pipeline/session_rebuild.h"

namespace cicerone::cli {
namespace {

struct Common {
  std::string session, out;
  bool rebuild = false;
};

std::optional<Common> parseCommon(QCommandLineParser& parser, const QStringList& args, const char* command) {
  parser.addHelpOption();
  parser.addOption({"session", "The session file (*.cicerone).", "file"});
  parser.addOption({"out", "Where to write.", "path"});
  parser.addOption({"rebuild", "Rebuild the map from the journal first, when the cache is older."});
  parser.process(args);
  if (!parser.isSet("session") || !parser.isSet("out")) {
    std::fprintf(stderr, "%s: --session FILE and --out PATH are required\n", command);
    return std::nullopt;
  }
  return Common{parser.value("session").toStdString(), parser.value("out").toStdString(), parser.isSet("rebuild")};
}

}  // namespace

int runExport(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Writes a session's results in one format: 3D models glb, obj, ply, ply-points, x3d, wrl; "
      "2D svg (floor plan), png and pgm (+ yaml; occupancy map), json and graphml (topological "
      "map), csv (trajectory).");
  parser.addOption({"format", "glb|obj|ply|ply-points|x3d|wrl|svg|png|pgm|json|graphml|csv", "name"});
  const auto common = parseCommon(parser, args, "export");
  if (!common) return 2;
  const std::string format = parser.value("format").toStdString();
  const auto model = exporting::modelFormatFromName(format);
  const auto flat = exporting::format2dFromName(format);
  if (!model && !flat) {
    std::fprintf(stderr, "export: --format: unknown format '%s'\n", format.c_str());
    return 2;
  }
  auto results = sessionResults(common->session, common->rebuild, "export");
  if (!results) {
    std::fprintf(stderr, "export: %s\n", results.error().message.c_str());
    return 1;
  }
  const Status written = model ? exporting::writeModel(*results, *model, common->out)
                               : exporting::writeExport2d(*results, *flat, common->out);
  if (!written) {
    std::fprintf(stderr, "export: %s\n", written.error().message.c_str());
    return 1;
  }
  std::printf("export:           %s written (%zu walls, %zu nodes, %zu poses)\n", common->out.c_str(),
              results->plan.walls.size(), results->topology.nodes().size(), results->trajectory.size());
  return 0;
}

int runExhibit(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Writes an exhibition package: a folder that opens offline in a browser (index.html) with "
      "the 3D model, the U-nodes as labelled hotspots, the floor plan and a README for the staff.");
  const auto common = parseCommon(parser, args, "exhibit");
  if (!common) return 2;
  auto results = sessionResults(common->session, common->rebuild, "exhibit");
  if (!results) {
    std::fprintf(stderr, "exhibit: %s\n", results.error().message.c_str());
    return 1;
  }
  exporting::ExhibitOptions options;
  options.plan_svg = exporting::sessionFloorPlanSvg(*results);
  if (auto s = exporting::writeExhibitPackage(*results, common->out, options); !s) {
    std::fprintf(stderr, "exhibit: %s\n", s.error().message.c_str());
    return 1;
  }
  std::printf("exhibit:          %s/index.html (%zu walls, %zu nodes)\n", common->out.c_str(),
              results->plan.walls.size(), results->topology.nodes().size());
  return 0;
}

}  // namespace cicerone::cli
