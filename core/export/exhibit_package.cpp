#include "core/export/exhibit_package.h"

#include "core/common/text_file.h"
#include "core/common/xml_text.h"

#include <filesystem>
#include <system_error>

#include "core/export/glb_writer.h"
#include "core/export/model_files.h"

#ifndef CICERONE_EXHIBIT_VIEWER_DIR
#define CICERONE_EXHIBIT_VIEWER_DIR ""
#endif

namespace cicerone::exporting {
namespace {

namespace fs = std::filesystem;

constexpr const char* kViewerBundle = "viewer.bundle.js";
constexpr const char* kThreeLicence = "node_modules/three/LICENSE";

std::string indexHtml(const std::string& title, bool with_plan) {
  const std::string t = escapeXml(title.empty() ? "Cicerone model" : title);
  std::string html = R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="Cicerone">
<title>)" + t + R"(</title>
<style>
  html, body { margin: 0; height: 100%; font-family: sans-serif; color: #202124; }
  body { display: flex; flex-direction: column; }
  header { padding: 0.5rem 1rem; background: #3c3a36; color: #fff; }
  header h1 { margin: 0; font-size: 1.3rem; font-weight: normal; }
  main { flex: 1; display: flex; min-height: 0; }
  #stage { position: relative; flex: 1; overflow: hidden; }
  #viewer { position: absolute; inset: 0; }
  #hotspots { position: absolute; inset: 0; pointer-events: none; }
  .hotspot { position: absolute; transform: translate(-50%, -100%); pointer-events: auto;
             background: #e8710a; color: #fff; border: 2px solid #fff; border-radius: 1rem;
             padding: 0.2rem 0.7rem; font-size: 0.9rem; cursor: pointer; white-space: nowrap;
             box-shadow: 0 1px 4px rgba(0,0,0,0.4); }
  #status { position: absolute; top: 1rem; left: 1rem; }
  aside { width: 19rem; overflow-y: auto; padding: 0 1rem; background: #faf8f4;
          border-left: 1px solid #ddd; }
  aside h2 { font-size: 1.05rem; }
  #places { padding-left: 0; list-style: none; }
  #places button { background: none; border: none; color: #b3560a; cursor: pointer;
                   font-size: 1rem; padding: 0.2rem 0; text-align: left; }
  #info { background: #fff; border: 1px solid #ddd; padding: 0 0.8rem; }
  #info .category { color: #666; font-style: italic; }
  #plan img { width: 100%; border: 1px solid #ddd; background: #fff; }
</style>
</head>
<body>
<header><h1>)" + t + R"(</h1></header>
<main>
  <div id="stage">
    <div id="viewer"></div>
    <div id="hotspots"></div>
    <p id="status">Loading the model&hellip;</p>
  </div>
  <aside>
    <h2>Places</h2>
    <ul id="places"></ul>
    <div id="info" hidden></div>
)";
  if (with_plan)
    html += R"(    <section id="plan">
      <h2>Floor plan</h2>
      <a href="plan.svg" target="_blank"><img src="plan.svg" alt="Floor plan"></a>
    </section>
)";
  html += R"(    <p><small>Drag to turn, scroll to zoom, right-drag to move.</small></p>
  </aside>
</main>
<script src="model.js"></script>
<script src="viewer.js"></script>
</body>
</html>
)";
  return html;
}

std::string readme(const std::string& title, bool with_plan) {
  std::string text = "Cicerone exhibition package";
  if (!title.empty()) text += ": " + title;
  text += R"(

What it is
  A 3D model of the site as the robot mapped it, with the places the curator
  registered shown as labels. It runs in a web browser, offline: no internet,
  no server and no installation are needed.

How to show it
  1. Copy this whole folder (not just one file) to the exhibition computer.
  2. Double-click index.html. It opens in the default browser (Chrome,
     Chromium, Edge or Firefox).
  3. Drag with the mouse to turn the model, scroll to zoom, right-drag to move.
     Click a label (or a name in the "Places" list) to read about that place.

Files
  index.html        the page to open
  model.glb         the 3D model (glTF 2.0; opens in Blender and most 3D tools)
  model.js          the same model, packed for the page
  viewer.js         the viewer program (three.js)
)";
  if (with_plan)
    text += "  plan.svg          the floor plan (opens in any browser or drawing program)\n";
  text += R"(  LICENSE-three.txt the licence of three.js, which the viewer uses

If the page stays empty
  The browser's 3D graphics (WebGL) are switched off or not supported: turn on
  hardware acceleration in the browser's settings, or use another browser.
)";
  return text;
}

Status copyFile(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) return Error{"cannot copy " + from.string() + " to " + to.string() + ": " + ec.message()};
  return Ok{};
}

}  // namespace

std::string defaultExhibitViewerDir() { return CICERONE_EXHIBIT_VIEWER_DIR; }

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    for (int k = 18; k >= 0; k -= 6) out += kAlphabet[(v >> k) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const std::uint32_t v = (bytes[i] << 16) | (rest == 2 ? bytes[i + 1] << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

Status writeExhibitPackage(const SessionResults& results, const std::string& dir,
                           const ExhibitOptions& options) {
  const fs::path viewer = fs::path(options.viewer_dir) / kViewerBundle;
  if (options.viewer_dir.empty() || !fs::exists(viewer))
    return Error{"cannot write the exhibition package into " + dir + ": the viewer " +
                 viewer.string() + " is missing (built by the cicerone_exhibit_viewer target)"};
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{"cannot create " + dir + ": " + ec.message()};
  const fs::path out(dir);

  const ExhibitScene scene = buildExhibitScene(results, options.scene);
  const std::vector<std::uint8_t> glb = glbBytes(scene);
  const bool with_plan = !options.plan_svg.empty();
  const std::string model_js =
      "// The model as base64: a page opened from disk cannot fetch() model.glb.\n"
      "window.CICERONE_MODEL_GLB_BASE64 = \"" +
      base64(glb) + "\";\n";
  if (auto s = writeBytes((out / "model.glb").string(), glb); !s) return s;
  if (auto s = writeTextFile((out / "model.js").string(), model_js); !s) return s;
  if (auto s = copyFile(viewer, out / "viewer.js"); !s) return s;
  if (auto s = copyFile(fs::path(options.viewer_dir) / kThreeLicence, out / "LICENSE-three.txt");
      !s)
    return s;
  if (auto s = writeTextFile((out / "index.html").string(), indexHtml(results.title, with_plan)); !s)
    return s;
  if (auto s = writeTextFile((out / "README.txt").string(), readme(results.title, with_plan)); !s)
    return s;
  if (with_plan)
    if (auto s = writeTextFile((out / "plan.svg").string(), options.plan_svg); !s) return s;
  return Ok{};
}

}  // namespace cicerone::exporting
