#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QScreen>
#include <QSettings>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTimer>
#include <cstdio>
#include <QTranslator>

#include "app/floor_plan_controller.h"
#include "app/main_window.h"
#include "app/wall_texture_controller.h"
#include "app/session_files.h"
#include "app/session_controller.h"
#include "app/simulator_options_cli.h"
#include "widgets/camera_view.h"
#include "widgets/vtk_widget.h"

using namespace cicerone;

namespace {

/// Loads Cicerone's and Qt's own translations for `language` ("it", "en", or a locale name).
void installTranslations(QApplication& app, const QString& language) {
  if (language.startsWith("en")) return;
  auto* ours = new QTranslator(&app);
  if (ours->load(QStringLiteral(":/i18n/cicerone_%1.qm").arg(language.left(2))))
    app.installTranslator(ours);
  auto* qt = new QTranslator(&app);
  if (qt->load(QStringLiteral("qtbase_%1").arg(language.left(2)),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    app.installTranslator(qt);
}

const QCommandLineOption kLogOption("log", "Replay a CARMEN log (.clf, .gz, .bz2).", "file");
const QCommandLineOption kLangOption("lang", "Interface language (en, it).", "code");
const QCommandLineOption kShotOption("screenshot", "Save a screenshot of the window.", "png");
const QCommandLineOption kQuitOption("quit-after", "Quit after this many seconds.", "s");
const QCommandLineOption kPlanOption("floor-plan-after",
                                     "Extract the floor plan after this many seconds, as Map → "
                                     "Extract floor plan does (for scripts and screenshots).",
                                     "s");
// Not "--session": QGuiApplication takes "-session ID" (X11 session management) out of the
// arguments before any parser sees them.
const QCommandLineOption kSessionOption(
    "session-file",
    "A session file (*.cicerone): an existing one is opened for review (its map at once, "
    "rebuilt from the journal if a crash left the cache behind); a new name records the "
    "simulator session into it. Without it, sessions are recorded under the user's data folder.",
    "file");
const QCommandLineOption kQuitTexturedOption(
    "quit-when-textured", "Quit (after the screenshot) as soon as the walls are textured; "
    "--quit-after still bounds the wait.");
const QCommandLineOption kNoRecordOption("no-record", "Do not record the session to a file.");
const QCommandLineOption kFollowOption("follow", "Engage FOLLOW as soon as the session starts.");
const QCommandLineOption kCompleteOption("complete-after-quit",
                                         "When the guidance ends (QUIT), start map completion, as "
                                         "Session → Complete map does.");
const QCommandLineOption kScriptOption("scripted-curator",
                                       "Simulator: the curator's tour commands (nodes with labels, "
                                       "QUIT) are carried out as if she pressed the buttons; implies --follow.");

void setUpParser(QCommandLineParser& parser) {
  parser.setApplicationDescription(QStringLiteral(
      "Cicerone: supervised robot mapping of cultural-heritage sites. Without options it opens "
      "the museum simulator."));
  parser.addHelpOption();
  parser.addVersionOption();
  app_cli::addSimulatorOptions(parser);
  parser.addOptions({kLogOption, kLangOption, kShotOption, kQuitOption, kFollowOption, kScriptOption,
                     kPlanOption, kSessionOption, kNoRecordOption, kQuitTexturedOption, kCompleteOption});
}

void setApplicationNames() {
  QCoreApplication::setOrganizationName(QStringLiteral("Cicerone"));
  QCoreApplication::setApplicationName(QStringLiteral("Cicerone"));
  QCoreApplication::setApplicationVersion(QStringLiteral(CICERONE_VERSION));
}

/// --help and --version must work without a display (over ssh, in scripts): they are answered
/// before any window system is touched.
bool asksForHelpOrVersion(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QByteArray a(argv[i]);
    if (a == "--help" || a == "-h" || a == "-?" || a == "--help-all" || a == "--version" || a == "-v")
      return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  QElapsedTimer since_start;
  since_start.start();
  if (asksForHelpOrVersion(argc, argv)) {
    QCoreApplication core(argc, argv);
    setApplicationNames();
    QCommandLineParser parser;
    setUpParser(parser);
    parser.process(core);  // prints and exits
    return 0;
  }
  // VTK needs an OpenGL 3.2 core context: the default format must be set before the app exists.
  widgets::VtkWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  setApplicationNames();
  QCommandLineParser parser;
  setUpParser(parser);
  parser.process(app);

  const QString language = parser.isSet(kLangOption)
                               ? parser.value(kLangOption)
                               : QSettings().value("ui/language", QLocale::system().name()).toString();
  installTranslations(app, language);

  app::MainWindow window;
  window.show();
  bool opened = false;
  const QString session_path = parser.value(kSessionOption);
  if (!session_path.isEmpty() && QFileInfo::exists(session_path)) {
    if (!window.sessionFiles()->openSession(session_path)) return 1;
    // Measured for docs/sessions.md: from the start of the process to the map on screen.
    QTimer::singleShot(0, &window, [&since_start] {
      std::fprintf(stderr, "cicerone: session shown %.2f s after start\n", since_start.elapsed() / 1000.0);
    });
  } else if (parser.isSet(kLogOption)) {
    opened = window.openLog(parser.value(kLogOption));
  } else {
    auto options = app_cli::simulatorOptionsFrom(parser);
    if (!options) {
      qCritical("%s", qPrintable(QString::fromStdString(options.error().message)));
      return 2;
    }
    auto o = options.value();
    // A scripted curator leads the robot as the CLI's guided tours do: she waits for it.
    if (parser.isSet(kScriptOption)) {
      o.curator_waits_beyond = 2.3;
      o.curator_waits_for_look_around = 15.0;  // the robot looks around at each of her nodes
      o.curator_returns_after = 20.0;          // and comes back for it when it lost her
    }
    const QString record = parser.isSet(kNoRecordOption) ? QString()
                           : !session_path.isEmpty()     ? session_path
                                                         : app::SessionFiles::automaticSessionPath();
    opened = window.openSimulator(app_cli::worldFrom(parser), o, record);
  }
  auto speed = app_cli::speedFrom(parser, 1.0);
  if (!speed) {
    qCritical("%s", speed.error().message.c_str());
    return 2;
  }
  window.setSpeed(*speed);
  if (opened) window.startSession();
  if (opened && parser.isSet(kScriptOption)) window.session().setScriptedCurator(true);
  if (opened && (parser.isSet(kFollowOption) || parser.isSet(kScriptOption))) window.setFollowEngaged(true);

  window.setCompleteAfterQuit(parser.isSet(kCompleteOption));
  if (parser.isSet(kPlanOption)) {
    const int ms = int(parser.value(kPlanOption).toDouble() * 1000.0);
    QTimer::singleShot(ms, &window, [&window] { window.floorPlan()->extract(); });
  }
  {
    const QString shot = parser.value(kShotOption);
    const bool quit = parser.isSet(kQuitTexturedOption);
    QObject::connect(window.wallTexture(), &cicerone::app::WallTextureController::texturingFinished, &window,
                     [&window, shot, quit](int faces) {
                       std::fprintf(stderr, "cicerone: walls textured: %d faces\n", faces);
                       if (!quit) return;
                       if (!shot.isEmpty()) window.grab().save(shot);
                       window.close();
                     });
  }
  if (parser.isSet(kQuitOption)) {
    const int ms = int(parser.value(kQuitOption).toDouble() * 1000.0);
    const QString shot = parser.value(kShotOption);
    QTimer::singleShot(ms, &window, [&window, shot] {
      if (!shot.isEmpty()) window.grab().save(shot);
      window.close();
    });
  }
  return app.exec();
}
