#pragma once

#include <string>

#include "core/common/result.h"
#include "core/export/exhibit_scene.h"
#include "core/export/session_results.h"

namespace cicerone::exporting {

/// Where the build put the bundled viewer (viewer.bundle.js and its node_modules): the build
/// tree's npm install, fixed at compile time. An installed app passes its own folder.
std::string defaultExhibitViewerDir();

struct ExhibitOptions {
  std::string plan_svg;  ///< the floor plan drawing, written as plan.svg (left out when empty)
  std::string viewer_dir = defaultExhibitViewerDir();
  SceneOptions scene;
};

/// Writes an exhibition package into `dir` (made if missing): model.glb, model.js (the same
/// model as base64, since a page opened from disk cannot fetch() a sibling file), viewer.js
/// (three.js bundled), index.html with the U-nodes as clickable labelled hotspots, plan.svg,
/// README.txt for the staff and three.js's licence. Works offline, from file://.
Status writeExhibitPackage(const SessionResults& results, const std::string& dir,
                           const ExhibitOptions& options = {});

/// Standard base64 (RFC 4648, with padding).
std::string base64(const std::vector<std::uint8_t>& bytes);

}  // namespace cicerone::exporting
