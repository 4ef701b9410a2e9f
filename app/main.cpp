#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QScreen>
#include <QSettings>
#include <QTimer>
#include <QTranslator>

#include "app/main_window.h"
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

}  // namespace

int main(int argc, char** argv) {
  // VTK needs an OpenGL 3.2 core context: the default format must be set before the app exists.
  widgets::VtkWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Cicerone"));
  QApplication::setApplicationName(QStringLiteral("Cicerone"));
  QApplication::setApplicationVersion(QStringLiteral(CICERONE_VERSION));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Cicerone: supervised robot mapping of cultural-heritage sites. Without options it opens "
      "the museum simulator."));
  parser.addHelpOption();
  parser.addVersionOption();
  app_cli::addSimulatorOptions(parser);
  const QCommandLineOption log_option("log", "Replay a CARMEN log (.clf, .gz, .bz2).", "file");
  const QCommandLineOption lang_option("lang", "Interface language (en, it).", "code");
  const QCommandLineOption shot_option("screenshot", "Save a screenshot of the window.", "png");
  const QCommandLineOption quit_option("quit-after", "Quit after this many seconds.", "s");
  parser.addOptions({log_option, lang_option, shot_option, quit_option});
  parser.process(app);

  const QString language = parser.isSet(lang_option)
                               ? parser.value(lang_option)
                               : QSettings().value("ui/language", QLocale::system().name()).toString();
  installTranslations(app, language);

  app::MainWindow window;
  window.show();
  bool opened = false;
  if (parser.isSet(log_option)) {
    opened = window.openLog(parser.value(log_option));
  } else {
    auto options = app_cli::simulatorOptionsFrom(parser);
    if (!options) {
      qCritical("%s", qPrintable(QString::fromStdString(options.error().message)));
      return 2;
    }
    opened = window.openSimulator(app_cli::worldFrom(parser), options.value());
  }
  auto speed = app_cli::speedFrom(parser, 1.0);
  if (!speed) {
    qCritical("%s", speed.error().message.c_str());
    return 2;
  }
  window.setSpeed(*speed);
  if (opened) window.startSession();

  if (parser.isSet(quit_option)) {
    const int ms = int(parser.value(quit_option).toDouble() * 1000.0);
    const QString shot = parser.value(shot_option);
    QTimer::singleShot(ms, &window, [&window, shot] {
      if (!shot.isEmpty()) window.grab().save(shot);
      window.close();
    });
  }
  return app.exec();
}
