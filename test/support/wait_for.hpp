#pragma once
// For tests of threads: polls `done` every millisecond until it holds or `limit` has passed, and
// says which. The limit is generous: it bounds a failing test, it does not time a passing one.

#include <chrono>
#include <thread>

namespace lrodom::test {

template <typename Pred>
bool wait_for(Pred done, std::chrono::seconds limit = std::chrono::seconds(20)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace lrodom::test
