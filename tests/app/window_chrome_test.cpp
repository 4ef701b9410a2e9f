// The window's chrome on its own, under Xvfb: what must stay in sight (the emergency stop and
// FOLLOW, however narrow the window and whatever layout was saved) and the interface language.
#include <QApplication>
#include <QMenuBar>
#include <QSettings>
#include <QToolBar>
#include <QToolButton>
#include <QTranslator>
#include <QtTest>

#include "app/main_window.h"
#include "widgets/vtk_widget.h"

using namespace cicerone;

class WindowChromeTest : public QObject {
  Q_OBJECT
 private slots:
  void emergencyStopStaysInSightInANarrowWindow();
  void italianTranslationIsSelectable();
};

// The emergency stop, FOLLOW and the follow state stay in sight however narrow the window (a
// toolbar too long for it hides its last buttons behind "»"), in the longer Italian labels too,
// and also when the saved layout (an older build's) had the safety toolbar after the session's.
void WindowChromeTest::emergencyStopStaysInSightInANarrowWindow() {
  {
    app::MainWindow old;
    auto* safety = old.findChild<QToolBar*>("toolbar.safety");
    QVERIFY(safety);
    old.removeToolBar(safety);
    old.addToolBar(Qt::TopToolBarArea, safety);  // the order before session 13
    safety->show();
    QSettings().setValue("window/state", old.saveState());
  }
  QTranslator italian;
  QVERIFY(italian.load(QStringLiteral(CICERONE_QM_DIR "/cicerone_it.qm")));
  for (const bool translated : {false, true}) {
    if (translated) QApplication::installTranslator(&italian);
    for (const QSize size : {QSize(1024, 700), QSize(1280, 800), QSize(1600, 1000)}) {
      app::MainWindow w;
      w.resize(size);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QTest::qWait(50);
      for (const char* name : {"emergencyStopButton", "followButton", "followState"}) {
        auto* widget = w.findChild<QWidget*>(name);
        QVERIFY(widget);
        const QRect inWindow(widget->mapTo(&w, QPoint(0, 0)), widget->size());
        QVERIFY2(widget->isVisible() && w.rect().contains(inWindow),
                 qPrintable(QStringLiteral("%1 out of sight in a %2 x %3 window").arg(name).arg(size.width()).arg(size.height())));
      }
    }
  }
  QApplication::removeTranslator(&italian);
}

void WindowChromeTest::italianTranslationIsSelectable() {
  QTranslator italian;
  QVERIFY(italian.load(QStringLiteral(CICERONE_QM_DIR "/cicerone_it.qm")));
  QApplication::installTranslator(&italian);
  {
    app::MainWindow w;
    auto* estop = w.findChild<QToolButton*>("emergencyStopButton");
    QVERIFY(estop);
    QCOMPARE(estop->text(), QStringLiteral("ARRESTO DI EMERGENZA"));
    QStringList menus;
    for (QAction* a : w.menuBar()->actions()) menus << a->text();
    QVERIFY2(menus.contains(QStringLiteral("&Sessione")) && menus.contains(QStringLiteral("&Modifica")), qPrintable(menus.join(", ")));
  }
  QApplication::removeTranslator(&italian);
  app::MainWindow english;
  QCOMPARE(english.findChild<QToolButton*>("emergencyStopButton")->text(),
           QStringLiteral("EMERGENCY STOP"));
}

int main(int argc, char** argv) {
  widgets::VtkWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CiceroneTest");
  WindowChromeTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "window_chrome_test.moc"
