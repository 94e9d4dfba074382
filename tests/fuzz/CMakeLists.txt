# SPDX-License-Identifier: GPL-2.0-or-later
# The libFuzzer targets (clang only, -DMATHC_FUZZ=ON); .ci/fuzz builds and runs them.
# fuzz_language: bytes as Math-c text, run by a numeric session and evaluated symbolically.
add_executable(fuzz_language fuzz_language.cpp)
target_link_libraries(fuzz_language PRIVATE mathc::symbolic)
mathc_setup_target(fuzz_language)
target_link_options(fuzz_language PRIVATE -fsanitize=fuzzer)

# fuzz_engine: bytes as choices that build a well-formed suite, decided in-process by the engine's stages.
add_executable(fuzz_engine fuzz_engine.cpp)
target_link_libraries(fuzz_engine PRIVATE mathc::cli)
mathc_setup_target(fuzz_engine)
target_link_options(fuzz_engine PRIVATE -fsanitize=fuzzer)
