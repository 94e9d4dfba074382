#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/package.sh SOURCE BUILD deb|numeric: the two other ways the project ships, one a test. The .deb is
# made from BUILD as CTest left it, built (cpack's first step then makes nothing); the numeric-only build is a
# tree of its own. Both run beside other tests.
#  - deb: cpack in BUILD makes the .deb packages of cmake/debian.cmake: mathc-verify (the program, stripped, its man
#    page, completions, suites and variants, docs and examples, a copyright file; its dependencies the Debian
#    packages of the libraries it links), mathc-verify-dev and mathc-verify-dbgsym; lintian, where installed,
#    reports no error on them;
#  - numeric: a numeric-only build (-DMATHC_NUMERIC_ONLY=ON) configures without GiNaC or CLN, installs mathc::core whose
#    package needs only Eigen, and a program built on it with find_package(mathc) runs.
set -euo pipefail
source=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
part=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
source "$source/tests/cmake/core_consumer/check_core_consumer.sh"

if [ "$part" = deb ]; then
  command -v dpkg-shlibdeps >/dev/null || { echo "skipped: no dpkg-shlibdeps (Debian: dpkg-dev)"; exit 0; }
  (cd "$work" && cpack --config "$build/CPackConfig.cmake" -B "$work/deb" >"$work/cpack.log" 2>&1) ||
    fail "cpack: $(tail -20 "$work/cpack.log")"
  # The -dbgsym package is a .ddeb, as Debian names them.
  deb_of() {
    local file
    for file in "$work"/deb/"$1"_*.deb "$work"/deb/"$1"_*.ddeb; do
      [ -f "$file" ] && { echo "$file"; return; }
    done
    fail "cpack made no $1 package: $(ls "$work/deb")"
  }
  program=$(deb_of mathc-verify) dev=$(deb_of mathc-verify-dev) dbgsym=$(deb_of mathc-verify-dbgsym)
  [ -f "$program" ] && [ -f "$dev" ] && [ -f "$dbgsym" ] || fail "the packages: $program $dev $dbgsym"
  depends=$(dpkg-deb -f "$program" Depends)
  for package in libginac libcln libflint libedit2; do
    [[ $depends == *"$package"* ]] || fail "the .deb does not depend on $package: $depends"
  done
  [[ $(dpkg-deb -f "$program" Maintainer) =~ ^[^\<]+\ \<[^@\>]+@[^\>]+\>$ ]] ||
    fail "a maintainer that is not 'Name <address>': $(dpkg-deb -f "$program" Maintainer)"
  (($(dpkg-deb -f "$program" Description | wc -l) > 3)) || fail "no long description: $(dpkg-deb -f "$program" Description)"
  # The program's files, the dev files in the -dev package alone, and the symbols by build id.
  contents=$(dpkg-deb -c "$program")
  for path in ./usr/bin/mathc-verify ./usr/share/bash-completion/completions/mathc-verify \
              ./usr/share/zsh/vendor-completions/_mathc-verify ./usr/share/fish/vendor_completions.d/mathc-verify.fish \
              ./usr/share/man/man1/mathc-verify.1.gz ./usr/share/doc/mathc-verify/copyright \
              ./usr/share/doc/mathc-verify/examples/first.mcv ./usr/share/mathc-verify/proofs/cb.mcv; do
    [[ $contents == *"$path"* ]] || fail "the mathc-verify package has no $path"
  done
  [[ $contents != *./usr/include/* && $contents != *./usr/lib/cmake/* ]] || fail "the program package holds dev files"
  dev_contents=$(dpkg-deb -c "$dev")
  for path in ./usr/include/mathc/mathc.hpp ./usr/lib/cmake/mathc/mathc-config.cmake ./usr/lib/pkgconfig/mathc.pc \
              ./usr/lib/libmathc_proofs.a ./usr/share/doc/mathc-verify-dev/copyright; do
    [[ $dev_contents == *"$path"* ]] || fail "the mathc-verify-dev package has no $path"
  done
  # Its static libraries without debug information, as Debian ships them; their symbols kept, for linking.
  dpkg-deb -x "$dev" "$work/dev"
  for archive in "$work"/dev/usr/lib/libmathc_*.a; do
    sections=$(readelf -S "$archive") symbols=$(nm "$archive")
    [[ $sections != *.debug_info* ]] || fail "${archive##*/} in the -dev package has debug information"
    [[ $symbols == *" T "* ]] || fail "${archive##*/} in the -dev package has no symbols"
  done
  [[ $(dpkg-deb -c "$dbgsym") =~ \./usr/lib/debug/\.build-id/[0-9a-f]{2}/[0-9a-f]+\.debug ]] ||
    fail "the dbgsym package has no .build-id/*.debug: $(dpkg-deb -c "$dbgsym")"
  # Every suite and variant, as install.sh checks an install.
  while read -r file; do
    [[ $contents == *"./usr/share/mathc-verify/proofs/${file#./}"* ]] || fail "the .deb has no suite file $file"
  done < <(cd "$source/proofs/suites" && find . -type f)
  # The program stripped: its symbols are in the -dbgsym package.
  dpkg-deb -x "$program" "$work/unpacked"
  if readelf -S "$work/unpacked/usr/bin/mathc-verify" | grep -q '\.symtab\|\.debug_info'; then
    fail "the program is not stripped"
  fi
  # lintian (Debian: lintian), where it is installed: no error.
  if command -v lintian >/dev/null; then
    lintian --tag-display-limit 0 "$program" "$dev" "$dbgsym" >"$work/lintian.txt" 2>&1 || true
    if grep '^E: ' "$work/lintian.txt"; then fail "lintian reports errors (above); all it said: $(cat "$work/lintian.txt")"; fi
    echo "lintian: $(grep -c '^W: ' "$work/lintian.txt") warnings, no error"
  fi
  echo "packaged: the program, -dev and -dbgsym packages"
  exit 0
fi
[ "$part" = numeric ] || fail "usage: package.sh SOURCE BUILD deb|numeric"

cmake -S "$source" -B "$work/numeric" -DMATHC_NUMERIC_ONLY=ON -DMATHC_BUILD_TESTS=OFF >"$work/configure.log" 2>&1 ||
  fail "the numeric-only configure: $(tail -20 "$work/configure.log")"
cmake --build "$work/numeric" -j2 >"$work/build.log" 2>&1 || fail "the numeric-only build: $(tail -20 "$work/build.log")"
cmake --install "$work/numeric" --prefix "$work/prefix" >/dev/null
[ ! -e "$work/prefix/bin/mathc-verify" ] || fail "a numeric-only build installed the program"
check_core_consumer "$source" "$work" "$work/prefix"
echo "built: a numeric-only build that needs Eigen alone"
