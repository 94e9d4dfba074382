# SPDX-License-Identifier: GPL-2.0-or-later
# Tests of the sanitizer build itself (-DMATHC_SANITIZE=ON).
add_test(NAME "sanitize: the only leak lsan.supp hides is CLN's static string"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cln_leak.sh $<TARGET_FILE:mathc-verify>)
