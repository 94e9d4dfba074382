# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cmake/core_consumer: a program on mathc::core alone, found with find_package(mathc COMPONENTS core), which
# must need Eigen and nothing else (tests/cli/package.sh, tests/cli/install.sh).
cmake_minimum_required(VERSION 3.19)
project(core_consumer LANGUAGES CXX)
find_package(mathc 0.1 REQUIRED COMPONENTS core)
add_executable(core_consumer main.cpp)
target_link_libraries(core_consumer PRIVATE mathc::core)
