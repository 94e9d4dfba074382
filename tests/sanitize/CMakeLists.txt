# SPDX-License-Identifier: GPL-2.0-or-later
# Tests of the sanitizer build itself (-DMATHC_SANITIZE=ON).
add_library(leaky_library SHARED leaky_library.cpp)
add_executable(leaky_program leaky_program.cpp)
target_link_libraries(leaky_program PRIVATE leaky_library)
mathc_setup_target(leaky_program)
add_test(NAME "sanitize: LeakSanitizer ignores the libraries' static initialisers, and nothing else"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/static_init.sh $<TARGET_FILE:leaky_program> $<TARGET_FILE:mathc-verify>)
