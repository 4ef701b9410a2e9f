#pragma once

#include <QObject>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace cicerone::widgets::test {

/// Qt Test classes register themselves here; the test main runs one class or all of them.
using TestFactory = std::function<std::unique_ptr<QObject>()>;

inline std::vector<std::pair<std::string, TestFactory>>& testRegistry() {
  static std::vector<std::pair<std::string, TestFactory>> registry;
  return registry;
}

struct RegisterTest {
  RegisterTest(const char* name, TestFactory factory) {
    testRegistry().emplace_back(name, std::move(factory));
  }
};

}  // namespace cicerone::widgets::test

#define CICERONE_REGISTER_TEST(Class)                                   \
  static const ::cicerone::widgets::test::RegisterTest register_##Class{ \
      #Class, [] { return std::unique_ptr<QObject>(new Class); }}
