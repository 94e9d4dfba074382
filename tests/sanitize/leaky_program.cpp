// SPDX-License-Identifier: GPL-2.0-or-later
// tests/sanitize/leaky_program.cpp: leaks on purpose, each leak of its own size, for static_init.sh. The library
// it links leaks 777 bytes in its static initialiser, on every run: that one LeakSanitizer must ignore.
//   leaky_program none         no leak but the library initialiser's
//   leaky_program main         1234 bytes after main has started
//   leaky_program initialiser  4321 bytes in this program's own static initialiser
//   leaky_program library      555 bytes in the library's code, called from main
#include <cstdlib>
#include <cstring>

void leaky_library_leak_now();

namespace {

void *volatile kept;

// Allocated, then forgotten: no pointer to it is left in memory that LeakSanitizer scans.
__attribute__((noinline)) void leak(std::size_t size) {
  kept = std::malloc(size);
  kept = nullptr;
}

bool initialiser_leaks = false;

struct leaks_when_asked {
  leaks_when_asked() {
    const char *mode = std::getenv("LEAKY_PROGRAM_INITIALISER");
    initialiser_leaks = mode && std::strcmp(mode, "1") == 0;
    if (initialiser_leaks) leak(4321);
  }
} initialiser;

}  // namespace

int main(int argc, char **argv) {
  if (argc != 2) return 2;
  const char *mode = argv[1];
  if (std::strcmp(mode, "main") == 0) leak(1234);
  else if (std::strcmp(mode, "library") == 0) leaky_library_leak_now();
  else if (std::strcmp(mode, "initialiser") == 0) return initialiser_leaks ? 0 : 3;
  else if (std::strcmp(mode, "none") != 0) return 2;
  return 0;
}
