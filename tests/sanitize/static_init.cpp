// SPDX-License-Identifier: GPL-2.0-or-later
// tests/sanitize/static_init.cpp: linked into every program of a sanitizer build. LeakSanitizer ignores what
// the shared libraries allocate in their static initialisers, and checks everything allocated after them.
//
// CLN's initialisers lose a 26-byte string (cl_prin_globals: a global constructed twice). Suppressing that leak
// cost every process a start of llvm-symbolizer at exit, about 0.12 s, since the suppression is matched on names:
// a third of the sanitizer tests' time. Not making it a leak at all costs nothing. The window is exact: the
// executable's .preinit_array runs before any shared library's initialiser, and a constructor of priority 101
// runs first among the executable's own, after all of theirs. tests/sanitize/static_init.sh holds it to that.
#include <sanitizer/lsan_interface.h>

namespace {

void ignore_libraries_initialisers() { __lsan_disable(); }

__attribute__((constructor(101))) void check_from_the_programs_initialisers() { __lsan_enable(); }

}  // namespace

__attribute__((section(".preinit_array"), used)) static void (*const mathc_lsan_preinit)() =
    ignore_libraries_initialisers;
