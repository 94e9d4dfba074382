# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cmake/consumer: a project of someone else's that uses mathc through find_package(mathc), from an install
# (-DCMAKE_PREFIX_PATH=PREFIX, tests/cli/install.sh) or from a build tree (-Dmathc_DIR=BUILD, tests/cmake/).
cmake_minimum_required(VERSION 3.19)
project(consumer LANGUAGES CXX)
find_package(mathc 0.1 REQUIRED)
add_executable(consumer main.cpp)
# mathc::proofs links FLINT, Arb and Calcium privately: mathc-config.cmake must have found them.
target_link_libraries(consumer PRIVATE mathc::core mathc::symbolic mathc::proofs)
