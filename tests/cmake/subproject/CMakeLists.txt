# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cmake/subproject: a project that builds mathc with add_subdirectory(), only configured (tests/cmake/
# check.sh): the options that default to the top-level project are off, and the targets are there by name.
cmake_minimum_required(VERSION 3.19)
project(parent LANGUAGES C CXX)
add_subdirectory(${MATHC_SOURCE_DIR} mathc)
foreach(option MATHC_INSTALL MATHC_BUILD_TESTS MATHC_BUILD_BENCHMARKS)
  if(${option})
    message(FATAL_ERROR "${option} is ON in a subproject")
  endif()
endforeach()
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/main.cpp)
target_link_libraries(consumer PRIVATE mathc::core mathc::symbolic mathc::proofs)
