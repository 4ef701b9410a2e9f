// cicerone-cli: the same core and drivers as the GUI, without a screen.
#include <QCoreApplication>
#include <QStringList>
#include <cstdio>

#include "app/cli/commands.h"

using namespace cicerone;

namespace {

void printUsage() {
  std::printf(
      "Usage: cicerone-cli <command> [options]\n\n"
      "Commands:\n"
      "  replay    --log FILE [--speed max|X]   replay a CARMEN log through the engine\n"
      "  simulate  [--world WORLD] [--tour NAME] [--follow --report FILE] [--duration S] [--speed max|X]\n"
      "            run the simulator headless (with --follow: a whole guided tour)\n"
      "  slam      --log FILE [--out TRAJ] [--map PREFIX] [--threads N]  2D laser SLAM\n"
      "  people    --log FILE --out TRACKS.csv [--truth CSV]  detect and track people in a log\n"
      "  help      this text; 'cicerone-cli <command> --help' for a command's options\n");
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("cicerone-cli"));
  QCoreApplication::setApplicationVersion(QStringLiteral(CICERONE_VERSION));
  QStringList args = app.arguments();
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
  std::fprintf(stderr, "cicerone-cli: unknown command '%s'\n\n", qPrintable(command));
  printUsage();
  return 2;
}
