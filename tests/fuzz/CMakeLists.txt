# SPDX-License-Identifier: GPL-2.0-or-later
# The libFuzzer target (clang only, -DMATHC_FUZZ=ON); .ci/fuzz builds and runs it.
add_executable(fuzz_language fuzz_language.cpp)
target_link_libraries(fuzz_language PRIVATE mathc::symbolic)
mathc_setup_target(fuzz_language)
target_link_options(fuzz_language PRIVATE -fsanitize=fuzzer)
