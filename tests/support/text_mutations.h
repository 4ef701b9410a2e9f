#pragma once

// Fuzz-style inputs for the readers of Cicerone's files: a good document with bytes flipped,
// dropped, duplicated or cut off, so that a test can check that each one gives a value or an
// error and never a crash.

#include <cstddef>
#include <random>
#include <string>

namespace cicerone::test_support {

/// Calls `check(text)` for `rounds` mutations of `good` (1 to 4 changes each), reproducibly.
template <typename Check>
void forEachMutation(const std::string& good, int rounds, unsigned seed, Check check) {
  std::mt19937 rng(seed);
  const std::string alphabet = "{}[]\":,.-+eE0123456789 truefalsn\\x<>&/";
  for (int round = 0; round < rounds; ++round) {
    std::string text = good;
    const int mutations = 1 + int(rng() % 4);
    for (int m = 0; m < mutations && !text.empty(); ++m) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + rng() % 8);
          break;
        case 2:
          text.insert(at, text.substr(at, 1 + rng() % 16));
          break;
        default:
          text.resize(at);
          break;
      }
    }
    check(text);
  }
}

}  // namespace cicerone::test_support
