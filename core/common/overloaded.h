#pragma once

namespace cicerone {

/// A visitor from lambdas, one per alternative: std::visit(Overloaded{[](const A&) {...}, ...}, v).
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};

}  // namespace cicerone
