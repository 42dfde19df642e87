#pragma once
// Replaces the global operator new and delete with counting ones, so that a test can
// show that code under test allocates nothing.  Include from exactly one file of a test
// executable.

#include <atomic>
#include <cstdlib>
#include <new>

namespace washout::test {
inline std::atomic<long> g_allocations{0};
/// Global allocations so far in this process.
inline long allocations() {
  return g_allocations.load();
}
}  // namespace washout::test

void* operator new(std::size_t n) {
  ++washout::test::g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// GCC 12 warns that free is called on what operator new returned once it inlines the pair
// (at -O1 and above; mingw-w64's g++ too): here both are these, malloc and free.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
