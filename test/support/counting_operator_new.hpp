#pragma once
// Replacements of the global operators new and delete that count every allocation, for the
// test binaries that check code allocates nothing per cycle. Include it in exactly one source
// file of such a binary (the definitions are the program's own operators, not inline), and
// read the count with lrodom::test::allocations(), or the calling thread's own with
// lrodom::test::thread_allocations() (a multi-threaded program where one thread must not
// allocate while others may).
//
// Every form is replaced, the nothrow ones included: std::stable_sort's buffer uses them, and a
// nothrow new left to the runtime would meet this free() in the deletes (AddressSanitizer
// reports the mismatch).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace lrodom::test {
// Relaxed: the tests read the count from the thread that allocates.
inline std::atomic<std::uint64_t> g_allocations{0};
inline std::uint64_t allocations() { return g_allocations.load(std::memory_order_relaxed); }
inline thread_local std::uint64_t t_allocations = 0;
inline std::uint64_t thread_allocations() { return t_allocations; }
}  // namespace lrodom::test

// Not inlined, new nor delete: g++ would otherwise see free() meet a new-expression's pointer
// and warn (-Wmismatched-new-delete), although these operators new are malloc.
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  lrodom::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++lrodom::test::t_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t al,
                                     const std::nothrow_t&) noexcept {
  lrodom::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++lrodom::test::t_allocations;
  const auto a = static_cast<std::size_t>(al);
  return std::aligned_alloc(a, (size + a - 1) / a * a);
}
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (void* p = operator new(size, std::nothrow)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t al) {
  if (void* p = operator new(size, al, std::nothrow)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new[](std::size_t size, std::align_val_t al) { return operator new(size, al); }
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t& tag) noexcept {
  return operator new(size, al, tag);
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t,
                                         const std::nothrow_t&) noexcept {
  std::free(p);
}
