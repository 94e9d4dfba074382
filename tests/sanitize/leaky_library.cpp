// SPDX-License-Identifier: GPL-2.0-or-later
// tests/sanitize/leaky_library.cpp: a shared library that leaks 777 bytes in its static initialiser, as CLN's
// does, and 555 bytes when leaky_library_leak_now() is called.
#include <cstdlib>

namespace {

void *volatile kept;

__attribute__((noinline)) void leak(std::size_t size) {
  kept = std::malloc(size);
  kept = nullptr;
}

struct leaks_at_load {
  leaks_at_load() { leak(777); }
} at_load;

}  // namespace

void leaky_library_leak_now() { leak(555); }
