// cicerone-cli: the same core and drivers as the GUI, without a screen.
#include <QCoreApplication>
#include <QGuiApplication>
#include <QStringList>
#include <cstdio>
#include <memory>
#include <string_view>

#include "app/cli/commands.h"

using namespace cicerone;

namespace {

void printUsage() {
  std::printf(
      "Usage: cicerone-cli <command> [options]\n\n"
      "Commands:\n"
      "  replay    (--log FILE | --session FILE) [--speed max|X]   replay a log or a session through the engine\n"
      "  simulate  [--world WORLD] [--tour NAME] [--follow|--ham --report FILE] [--session FILE] [--duration S] [--speed max|X]\n"
      "            run the simulator headless (with --follow: a whole guided tour)\n"
      "  slam      (--log FILE | --session FILE) [--out TRAJ] [--map PREFIX] [--threads N]  2D laser SLAM\n"
      "  people    --log FILE --out TRACKS.csv [--truth CSV]  detect and track people in a log\n"
      "  floorplan (--log FILE | --session FILE | --sim WORLD [--tour NAME]) --out PLAN.json [--svg F] [--png F]  vector floor plan\n"
      "  session   FILE [--verify] [--rebuild]  what a session holds; rebuild its map from the journal\n"
      "  export    --session FILE --format F --out PATH  glb obj ply ply-points x3d wrl svg png pgm json graphml csv\n"
      "  exhibit   --session FILE --out DIR  an exhibition package that opens offline in a browser\n"
      "  mosaic    IMAGES... --out MOSAIC.png [--homographies H.txt] [--method auto|harris|sift|akaze|orb]\n"
      "            register an ordered image sequence pair by pair and blend it into one mosaic\n"
      "  texture   --session FILE --out DIR [--resolution MM] [--model FILE.glb]\n"
      "            texture the walls from the camera images through their poses; coverage per wall face\n"
      "  help      this text; 'cicerone-cli <command> --help' for a command's options\n");
}

}  // namespace

int main(int argc, char** argv) {
  // floorplan draws PNGs with text, which needs a QGuiApplication; offscreen: no display needed.
  const bool gui = argc > 1 && std::string_view(argv[1]) == "floorplan";
  if (gui && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  // Read before the application exists: QGuiApplication takes "-session ID" (X11 session
  // management) out of argv, and --session is ours.
  QStringList args;
  for (int i = 0; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  const std::unique_ptr<QCoreApplication> app = gui ? std::make_unique<QGuiApplication>(argc, argv)
                                                    : std::make_unique<QCoreApplication>(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("cicerone-cli"));
  QCoreApplication::setApplicationVersion(QStringLiteral(CICERONE_VERSION));
  if (args.size() < 2 || args[1] == "help" || args[1] == "--help" || args[1] == "-h") {
    printUsage();
    return args.size() < 2 ? 2 : 0;
  }
  if (args[1] == "--version") {
    std::printf("cicerone-cli %s\n", CICERONE_VERSION);
    return 0;
  }
  const QString command = args.takeAt(1);
  if (command == "replay") return cli::runReplay(args);
  if (command == "simulate") return cli::runSimulate(args);
  if (command == "slam") return cli::runSlam(args);
  if (command == "people") return cli::runPeople(args);
  if (command == "floorplan") return cli::runFloorPlan(args);
  if (command == "session") return cli::runSession(args);
  if (command == "export") return cli::runExport(args);
  if (command == "exhibit") return cli::runExhibit(args);
  if (command == "mosaic") return cli::runMosaic(args);
  if (command == "texture") return cli::runTexture(args);
  std::fprintf(stderr, "cicerone-cli: unknown command '%s'\n\n", qPrintable(command));
  printUsage();
  return 2;
}
