#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""tests/cli/c_function.py BIN CC: `expand --format c --name f` is a complete C function. For each case it is
compiled with the C compiler CC (-Wall -Wextra -Werror: no undeclared input, no unused one), called at fixed inputs,
and its numbers compared with what `mathc-verify repl` prints for the same expression there at `format long`."""
import subprocess
import sys
import tempfile
from pathlib import Path

BIN, CC = sys.argv[1], sys.argv[2]

# expression, --vars, the inputs in Math-c, the same as C arguments, the C declaration of the result (None when
# the function returns it), the number of result elements and whether they are complex.
CASES = [
    ("U*V", "U V : quat", "U = [1 2 3 4]; V = [0.5 -1 2 0.25];",
     "(double[4]){1, 2, 3, 4}, (double[4]){0.5, -1, 2, 0.25}", "double r[4]", 4, False),
    ("sumsq(U) - 2*k", "U : quat; k : real", "U = [1 2 3 4]; k = 0.75;",
     "(double[4]){1, 2, 3, 4}, 0.75", None, 1, False),
    ("qinv(U)", "U : quat", "U = [1 -2 3 0.5];", "(double[4]){1, -2, 3, 0.5}", "double r[4]", 4, False),
    ("z*U + U(3)", "z : complex; U : quat", "z = 2-3i; U = [1 2 3 4];",
     "(double[2]){2, -3}, (double[4]){1, 2, 3, 4}", "double r[4][2]", 4, True),
    ("A^B", "A B : cquat", "A = [1+2i 0.5 -1i 3]; B = [2 1-1i 0 0.25i];",
     "(double[4][2]){{1, 2}, {0.5, 0}, {0, -1}, {3, 0}}, (double[4][2]){{2, 0}, {1, -1}, {0, 0}, {0, 0.25}}",
     "double r[4][2]", 4, True),
]


def repl_values(inputs, expression):
    out = subprocess.run([BIN, "repl"], input=f"format long\n{inputs}\n{expression}\n", capture_output=True,
                         text=True, check=True).stdout
    line = out.strip().splitlines()[-1]
    assert line.startswith("ans = "), out
    text = line[len("ans = "):].strip("[]")
    return [complex(t.replace("i", "j")) for t in text.split()]


failed = False
with tempfile.TemporaryDirectory() as work:
    for expression, variables, inputs, args, result, count, is_complex in CASES:
        function = subprocess.run([BIN, "expand", expression, "--vars", variables, "--format", "c", "--name", "f"],
                                  capture_output=True, text=True, check=True).stdout
        if result is None:
            call = 'printf("%.17g\\n", f(' + args + "));"
        else:
            call = f"{result}; f({args}, r);\n"
            call += f'  for (int k = 0; k < {count}; ++k) printf("' + \
                ('%.17g %.17g\\n", r[k][0], r[k][1]);' if is_complex else '%.17g\\n", r[k]);')
        source = Path(work, "f.c")
        source.write_text("#include <math.h>\n#include <stdio.h>\n\n" + function +
                          "\nint main(void) {\n  " + call + "\n  return 0;\n}\n")
        binary = Path(work, "f")
        compiled = subprocess.run([CC, "-std=c99", "-Wall", "-Wextra", "-Werror", str(source), "-o", str(binary),
                                   "-lm"], capture_output=True, text=True)
        if compiled.returncode != 0:
            print(f"FAILED: {expression}: the function does not compile:\n{function}\n{compiled.stderr}")
            failed = True
            continue
        rows = subprocess.run([str(binary)], capture_output=True, text=True, check=True).stdout.split("\n")
        got = [complex(*map(float, row.split())) if is_complex else complex(float(row)) for row in rows if row]
        want = repl_values(inputs, expression)
        close = len(got) == len(want) == count and all(abs(g - w) <= 1e-12 * max(1, abs(w)) for g, w in zip(got, want))
        if not close:
            print(f"FAILED: {expression}: the C function gives {got}, the REPL {want}\n{function}")
            failed = True
print("c_function: " + ("FAILED" if failed else f"{len(CASES)} functions compiled and agree with the REPL"))
sys.exit(1 if failed else 0)
