// The reader allocates nothing per line once open: counted by replacing the global operator new
// for this test binary (the other tests only pass through it).

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "drivers/capture/candump_reader.hpp"

namespace {

bool counting = false;  // this binary's tests run on one thread
std::size_t allocations = 0;

}  // namespace

void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace lrodom::drivers::capture {
namespace {

TEST(CandumpReaderAllocation, NoneAfterOpen) {
  std::string text;
  for (int k = 0; k < 2000; ++k) {
    text += "(1600000000.000000)  can0 123#1122334455667788\n# comment\n";
    text += "(1600000000.000000)  can9 123#11\n(1600000000.000000)  can0 12345678##5" +
            std::string(128, 'A') + " T\n(1.0) bad\n" + std::string(3000, 'x') + "\n";
  }
  constexpr CandumpBus kBuses[] = {{"can0", 0}};
  std::string error;
  auto reader = CandumpReader::open(fmemopen(text.data(), text.size(), "rb"), "log", kBuses, error);
  ASSERT_NE(reader, nullptr) << error;
  can::CanFrame frame;
  std::size_t frames = 0;
  counting = true;
  while (reader->next(frame) == CandumpReadStatus::kFrame) ++frames;
  counting = false;
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(frames, 4000u);
  EXPECT_EQ(reader->stats().too_long, 2000u);
}

}  // namespace
}  // namespace lrodom::drivers::capture
