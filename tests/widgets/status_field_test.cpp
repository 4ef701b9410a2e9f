// StatusField: text changes many times a second without asking the window for a new layout.
#include <QEvent>
#include <QHBoxLayout>
#include <QTest>

#include "tests/widgets/widget_test_registry.h"
#include "widgets/status_field.h"

using cicerone::widgets::StatusField;

namespace {

/// Counts the layout requests a widget receives.
class LayoutRequestCounter : public QObject {
 public:
  int count = 0;
  bool eventFilter(QObject*, QEvent* event) override {
    if (event->type() == QEvent::LayoutRequest) ++count;
    return false;
  }
};

}  // namespace

class StatusFieldTest : public QObject {
  Q_OBJECT

 private slots:
  void sizeHintsDoNotFollowEveryText() {
    StatusField field;
    field.setStatusText("pose 1.00, 2.00 m");
    const QSize first = field.sizeHint();
    QVERIFY(first.width() >= field.fontMetrics().horizontalAdvance("pose 1.00, 2.00 m"));
    field.setStatusText("pose 1.5, 2 m");  // shorter: keeps its width
    QCOMPARE(field.sizeHint(), first);
    field.setStatusText("pose -123.45, -678.90 m, and a good deal more text");  // longer: grows
    QVERIFY(field.sizeHint().width() > first.width());
    QVERIFY(field.sizeHint().width() >= field.fontMetrics().horizontalAdvance(field.text()));
    // The minimum never depends on the text: a long text cannot force the window wider.
    QVERIFY(field.minimumSizeHint().width() < first.width());
    QCOMPARE(field.toolTip(), field.text());
  }

  void changingDigitsCausesNoLayoutRequest() {
    QWidget window;
    auto* layout = new QHBoxLayout(&window);
    auto* field = new StatusField;
    layout->addWidget(field);
    field->setStatusText("t 10.0 s");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCoreApplication::processEvents();
    LayoutRequestCounter counter;
    window.installEventFilter(&counter);
    for (int i = 0; i < 50; ++i) {
      field->setStatusText(QStringLiteral("t %1 s").arg(10.0 + i * 0.1, 0, 'f', 1));
      QCoreApplication::processEvents();
    }
    QCOMPARE(counter.count, 0);
  }
};

CICERONE_REGISTER_TEST(StatusFieldTest);

#include "status_field_test.moc"
