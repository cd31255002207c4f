// Replaces the global operator new of reliability_tests to record the largest single request, so a
// test can show that a parser sized nothing by a count the input did not back with bytes.
#include <atomic>
#include <cstdlib>
#include <new>

#include "corpus.hpp"

namespace {
std::atomic<std::size_t> largest{0};
}  // namespace

std::size_t corpus::largestAllocation() { return largest.load(); }
void corpus::resetLargestAllocation() { largest.store(0); }

void* operator new(std::size_t size) {
  std::size_t seen = largest.load(std::memory_order_relaxed);
  while (size > seen && !largest.compare_exchange_weak(seen, size, std::memory_order_relaxed)) {
  }
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
