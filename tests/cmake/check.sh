#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cmake/check.sh CASE SOURCE BUILD: mathc used by another CMake project, without installing it.
#  build-tree  tests/cmake/consumer configured with -Dmathc_DIR=BUILD, through the mathc-config.cmake and
#              mathc-targets.cmake of the build tree, then built and run;
#  subproject  tests/cmake/subproject configured: mathc added with add_subdirectory() installs nothing and
#              builds no tests or benchmarks of its own.
set -euo pipefail
case=$1
source=$(cd "$2" && pwd)
build=$(cd "$3" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
source "$source/tests/cmake/consumer/check_consumer.sh"

case $case in
  build-tree)
    [ -f "$build/mathc-targets.cmake" ] || fail "no mathc-targets.cmake in $build"
    check_consumer "$source" "$work" "of the build tree" -Dmathc_DIR="$build"
    echo "the build tree is used through mathc-targets.cmake"
    ;;
  subproject)
    cmake -S "$source/tests/cmake/subproject" -B "$work/parent" -DMATHC_SOURCE_DIR="$source" \
      >"$work/configure.log" 2>&1 || fail "add_subdirectory(mathc): $(tail -20 "$work/configure.log")"
    ! grep -rl --include=cmake_install.cmake 'file(INSTALL' "$work/parent/mathc" ||
      fail "a subproject has install rules"
    [ ! -e "$work/parent/mathc/tests" ] || fail "a subproject builds its tests"
    echo "a subproject installs nothing and builds no tests"
    ;;
  *) fail "unknown case $case" ;;
esac
