# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cmake/core_consumer/check_core_consumer.sh, sourced: check_core_consumer SOURCE WORK PREFIX builds
# tests/cmake/core_consumer against the install in PREFIX with GiNaC (through pkg-config), FLINT and
# nlohmann-json each refused, runs it and checks what it prints; `fail` is the caller's.
check_core_consumer() {
  local source=$1 work=$2 prefix=$3 out
  cmake -S "$source/tests/cmake/core_consumer" -B "$work/core_consumer" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_FLINT=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON >"$work/core_consumer.log" 2>&1 ||
    fail "find_package(mathc COMPONENTS core) of $prefix: $(tail -20 "$work/core_consumer.log")"
  cmake --build "$work/core_consumer" >>"$work/core_consumer.log" 2>&1 ||
    fail "the core consumer: $(tail -20 "$work/core_consumer.log")"
  out=$("$work/core_consumer/core_consumer")
  [ "$out" = "$(printf '0 0 0 1\n1 0 0 0')" ] || fail "the core consumer of $prefix printed: $out"
}
