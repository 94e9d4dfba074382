# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cmake/consumer/check_consumer.sh, sourced: check_consumer SOURCE WORK WHAT CMAKE_ARGS... configures
# tests/cmake/consumer in WORK/consumer with CMAKE_ARGS (how it finds mathc, said as WHAT), builds and runs it, and
# checks what it prints; `fail` is the caller's.
check_consumer() {
  local source=$1 work=$2 what=$3
  shift 3
  cmake -S "$source/tests/cmake/consumer" -B "$work/consumer" "$@" >"$work/configure.log" 2>&1 ||
    fail "find_package(mathc) $what: $(tail -20 "$work/configure.log")"
  cmake --build "$work/consumer" >"$work/build.log" 2>&1 || fail "the consumer $what: $(tail -20 "$work/build.log")"
  local out
  out=$("$work/consumer/consumer")
  # GiNaC orders a product's factors by hash, which varies from run to run.
  [ "$out" = "$(printf '0 0 0 1\na*b\nproved')" ] || [ "$out" = "$(printf '0 0 0 1\nb*a\nproved')" ] ||
    fail "the consumer $what printed: $out"
}
