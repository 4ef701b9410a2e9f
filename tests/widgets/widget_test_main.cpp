// The widget tests' main: the default surface format must be set before QApplication exists,
// which QTEST_MAIN cannot do. An optional first argument names the one test class to run.
#include <QApplication>
#include <QTest>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/widgets/widget_test_registry.h"
#include "widgets/vtk_widget.h"

int main(int argc, char** argv) {
  cicerone::widgets::VtkWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);

  std::vector<char*> args(argv, argv + argc);
  std::string only;
  if (args.size() > 1 && args[1][0] != '-') {
    only = args[1];
    args.erase(args.begin() + 1);
  }
  int failures = 0;
  bool ran = false;
  for (const auto& [name, make] : cicerone::widgets::test::testRegistry()) {
    if (!only.empty() && name != only) continue;
    ran = true;
    const auto test = make();
    failures += QTest::qExec(test.get(), int(args.size()), args.data());
  }
  if (!ran) {
    std::fprintf(stderr, "no test class named '%s'\n", only.c_str());
    return 2;
  }
  return failures == 0 ? 0 : 1;
}
