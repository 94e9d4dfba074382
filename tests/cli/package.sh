#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/package.sh SOURCE BUILD: the two other ways the project ships.
#  - cpack in BUILD makes a .deb with the program, the man page, the completion, the suites and variants, whose
#    dependencies are the Debian packages of the libraries it links (GiNaC, CLN, FLINT, libedit);
#  - a numeric-only build (-DMATHC_NUMERIC_ONLY=ON) configures without GiNaC or CLN, installs mathc::core whose
#    package needs only Eigen, and a program built on it with find_package(mathc) runs.
set -euo pipefail
source=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }

if command -v dpkg-shlibdeps >/dev/null; then
  (cd "$work" && cpack --config "$build/CPackConfig.cmake" -B "$work/deb" >"$work/cpack.log" 2>&1) ||
    fail "cpack: $(tail -20 "$work/cpack.log")"
  deb=$(ls "$work"/deb/*.deb)
  depends=$(dpkg-deb -f "$deb" Depends)
  for package in libginac libcln libflint libedit2; do
    [[ $depends == *"$package"* ]] || fail "the .deb does not depend on $package: $depends"
  done
  contents=$(dpkg-deb -c "$deb")
  for path in ./usr/bin/mathc-verify ./usr/share/bash-completion/completions/mathc-verify \
              ./usr/share/mathc-verify/proofs/cb.mcv ./usr/lib/cmake/mathc/mathc-config.cmake; do
    [[ $contents == *"$path"* ]] || fail "the .deb has no $path"
  done
  # Every suite and variant, as install.sh checks an install.
  while read -r file; do
    [[ $contents == *"./usr/share/mathc-verify/proofs/${file#./}"* ]] || fail "the .deb has no suite file $file"
  done < <(cd "$source/proofs/suites" && find . -type f)
fi

cmake -S "$source" -B "$work/numeric" -DMATHC_NUMERIC_ONLY=ON -DMATHC_BUILD_TESTS=OFF >"$work/configure.log" 2>&1 ||
  fail "the numeric-only configure: $(tail -20 "$work/configure.log")"
cmake --build "$work/numeric" -j2 >"$work/build.log" 2>&1 || fail "the numeric-only build: $(tail -20 "$work/build.log")"
cmake --install "$work/numeric" --prefix "$work/prefix" >/dev/null
[ ! -e "$work/prefix/bin/mathc-verify" ] || fail "a numeric-only build installed the program"
mkdir "$work/consumer"
cat >"$work/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.19)
project(consumer LANGUAGES CXX)
find_package(mathc 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mathc::core)
CMAKE
cat >"$work/consumer/main.cpp" <<'CPP'
#include "core/cb.hpp"
#include "core/hamilton.hpp"

#include <iostream>

int main() {
  // i^j = k; and x0*x0 = [sumsq(x0) 0 0 0] = [1 0 0 0], as U*U is [sumsq(U) 0 0 0].
  mathc::num::quat const i(0, 1, 0, 0), j(0, 0, 1, 0), x0(1, 0, 0, 0);
  std::cout << mathc::num::hamilton(i, j).transpose() << "\n" << mathc::num::cb(x0, x0).transpose() << "\n";
}
CPP
# The package must not look for GiNaC (through pkg-config), FLINT or nlohmann-json: each is refused here.
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_FLINT=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON >"$work/consumer.log" 2>&1 ||
  fail "find_package(mathc) of the numeric-only install: $(tail -20 "$work/consumer.log")"
cmake --build "$work/consumer/build" >>"$work/consumer.log" 2>&1 || fail "the consumer: $(tail -20 "$work/consumer.log")"
out=$("$work/consumer/build/consumer")
[ "$out" = "$(printf '0 0 0 1\n1 0 0 0')" ] || fail "the numeric-only consumer printed: $out"
echo "packaged: a .deb with its Debian dependencies, and a numeric-only build that needs Eigen alone"
