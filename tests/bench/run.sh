#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/bench/run.sh [BUILD]: every benchmark of docs/performance.md, each a ratio against its peer measured in
# the same run: trials against a hand-written Eigen loop and a plain loop built at -O3 -march=native (mathc_bench),
# the plugin interface of `conform` against a C loop (mathc_bench), proofs against SymPy (sympy_bench.py), random
# dual-mode identities with a time limit and against SymPy (dual_bench.py), the re-bracketing family by method
# (rebracketing.py), `run --jobs 2` against `--jobs 1`, and the cost per identity of generated suites of 1,000 to
# 30,000 identities (scale.py). The JSON of each goes to BUILD/bench/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${1:-build}
bin=$build/cli/mathc-verify
out=$build/bench
mkdir -p "$out"
python=/usr/bin/python3  # Debian's, with python3-sympy

"$build/tests/bench/mathc_bench" --benchmark_filter=trials --benchmark_format=json >"$out/trials.json"
$python - "$out/trials.json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))["benchmarks"][0]
print(f'trials: {b["suite_ns_per_trial"]:.0f} ns a trial through the suite evaluator, {b["loop_ns_per_trial"]:.0f} ns '
      f'in the Eigen loop drawing from the same distribution: {b["ratio"]:.2f}x; '
      f'{b["native_loop_ns_per_trial"]:.0f} ns in plain arrays at -O3 -march=native: {b["ratio_to_native"]:.2f}x '
      f'({b["ratio_to_normals"]:.2f}x a loop drawing plain normals, {b["normals_loop_ns_per_trial"]:.0f} ns)')
PY

"$build/tests/bench/mathc_bench" --benchmark_filter=plugin --benchmark_format=json >"$out/conform.json"
$python - "$out/conform.json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))["benchmarks"][0]
print(f'conform: {b["batched_per_s"] / 1e6:.0f} M hamilton a second through the batched plugin interface, '
      f'{b["loop_per_s"] / 1e6:.0f} M in a C loop calling the same function: {b["batched_over_loop"]:.2f}x its rate '
      f'({b["calls_per_s"] / 1e6:.0f} M, {b["calls_over_loop"]:.2f}x, through conform\'s calls and answers)')
PY

$python tests/bench/sympy_bench.py "$bin" "$out/sympy.json" proofs/suites/*.mcv
$python tests/bench/dual_bench.py "$bin" "$out"
$python tests/bench/rebracketing.py "$bin" "$out/rebracketing.json"

$python - "$bin" <<'PY'
import subprocess, sys, time
def seconds(jobs):
    start = time.perf_counter()
    subprocess.run([sys.argv[1], "run", "--jobs", str(jobs)], stdout=subprocess.DEVNULL, check=False)
    return time.perf_counter() - start
one, two = seconds(1), seconds(2)
print(f"run: the default suites in {one:.2f} s with --jobs 1, {two:.2f} s with --jobs 2: {one / two:.2f}x")
PY
$python tests/bench/scale.py "$bin" 1000 10000 30000 >"$out/scale.txt"
head -3 "$out/scale.txt"
