# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/expand.cmake: `expand`, `matrix` and `classify` on the real executable (included from
# tests/cli/CMakeLists.txt, after mathc_cli_test); docs/expand.md's examples are run by doctest (tests/cli/CMakeLists.txt).

# --name: a whole C function, compiled and held against the REPL; a named LaTeX matrix.
find_program(MATHC_PYTHON3 python3)
find_program(MATHC_CC NAMES cc gcc clang)
if(MATHC_PYTHON3 AND MATHC_CC)
  add_test(NAME "mathc-verify: expand --format c --name is a function that compiles and agrees with the REPL"
           COMMAND ${MATHC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/c_function.py $<TARGET_FILE:mathc-verify> ${MATHC_CC})
endif()
mathc_cli_test("expand --format latex --name writes a named pmatrix" 0 "^W = \\\\begin\\{pmatrix\\}$"
  expand "U*V" --vars "U V : quat" --format latex --name W)
mathc_cli_test("expand --name must be a C name for C" 2 "error: --name '2x' is not a C name"
  expand "U" --vars "U : quat" --format c --name 2x)
mathc_cli_test("expand --name is not for text" 2 "error: --name is for --format c \\(a function\\) or latex"
  expand "U" --vars "U : quat" --name f)

mathc_cli_test("expand prints the CB product in a fixed term order" 0 "^\\[1\\] = -U0\\*V1\\+U1\\*V0-U2\\*V3\\+U3\\*V2$"
  expand "U*V" --vars "U V : quat")
mathc_cli_test("expand shows a common denominator once" 0 "^d = U0\\^2\\+U1\\^2\\+U2\\^2\\+U3\\^2$"
  expand "qinv(U)" --vars "U : quat")
mathc_cli_test("expand --format json has components" 0 "^\\{\"components\":\\[\"V0\",\"-V1\",\"-V2\",\"V3\"\\]"
  expand "x0*V" --vars "V : quat" --format json)
mathc_cli_test("expand --format json of a complex value has re and im" 0 "^\\{\"re\":\\[.*\\],\"im\":\\["
  expand "A^B" --vars "A B : cquat" --format json)
mathc_cli_test("expand --format latex is an align environment" 0 "^  \\{\\[3\\]\\} &= -U_\\{3\\}$"
  expand "U*x0" --vars "U : quat" --format latex)
mathc_cli_test("expand --format c writes r[k]" 0 "^r\\[3\\] = -U3;$"
  expand "U*x0" --vars "U : quat" --format c)
mathc_cli_test("expand --mode dual drops i^2" 0 "^re\\[0\\] = Ar0\\^2-Ar1\\^2-Ar2\\^2-Ar3\\^2$"
  expand "A^A" --vars "A : cquat" --mode dual)
mathc_cli_test("expand: a parse error names line and column" 2
  "^<expand>:1:5: error: expected '\\)' to close '\\(', got end of input$" expand "U*(V" --vars "U V : quat")
mathc_cli_test("expand: an undeclared input is an error in place" 2 "^<expand>:1:3: error: undefined name 'W'$"
  expand "U*W" --vars "U : quat")
mathc_cli_test("expand: bad --vars is an error" 2 "^mathc-verify expand: error: --vars 'U : quaternion': unknown variable kind"
  expand "U" --vars "U : quaternion")
mathc_cli_test("expand --collect and --factor exclude each other" 2 "excludes"
  expand "U*V" --vars "U V : quat" --collect U --factor)
mathc_cli_test("expand --collect of an unknown input" 2 "--collect W: no input named W"
  expand "U*V" --vars "U V : quat" --collect W)
mathc_cli_test("expand --help explains the formats" 0 "--format TEXT:\\{text,latex,json,c\\}" expand --help)
# Two processes print the same lines (GiNaC's own term order changes from run to run).
add_test(NAME "mathc-verify: expand prints the same lines in two runs"
         COMMAND sh -c "a=$(\"$1\" expand 'qinv(A)' --vars 'A : cquat' --mode dual); b=$(\"$1\" expand 'qinv(A)' --vars 'A : cquat' --mode dual); test -n \"$a\" && test \"$a\" = \"$b\""
                 sh $<TARGET_FILE:mathc-verify>)

mathc_cli_test("matrix of U^V by V is left multiplication" 0 "^\\[1\\]   U1   U0  -U3   U2$"
  matrix "U^V" --wrt V --vars "U V : quat")
mathc_cli_test("matrix of x0*V is diag(1,-1,-1,1)" 0 "^\\[2\\]   0   0  -1   0$"
  matrix "x0*V" --wrt V --vars "V : quat")
mathc_cli_test("matrix refuses what is not linear" 2
  "^mathc-verify matrix: error: U\\*V\\*V is not linear in V: the derivative of \\[0\\] by V0 and V0 is 2\\*U0, not 0$"
  matrix "U*V*V" --wrt V --vars "U V : quat")
mathc_cli_test("matrix --wrt an undeclared input" 2 "--wrt W: no input named W" matrix "U*V" --wrt W --vars "U V : quat")
mathc_cli_test("matrix --help explains M" 0 "EXPR = M·V" matrix --help)

mathc_cli_test("classify places the Hamilton product" 0
  "^\\| Hamilton product U\\^V \\| proved \\| refuted \\[[0-9]+\\] \\| refuted \\[[0-9]+\\] \\| proved \\| proved \\| proved \\|"
  classify ${PROJECT_SOURCE_DIR}/proofs/suites/classify.mcv --format md --jobs 2)
mathc_cli_test("classify: the CB product is not power-associative" 0
  "^power-associative +refuted \\[[0-9]+\\] +proved +proved +proved$" classify --jobs 2)
mathc_cli_test("classify --format json has rows and footnotes" 0 "^\\{\"rows\":\\[\\{\"key\":\"cb\""
  classify --format json --jobs 2)
mathc_cli_test("classify exits 1 when a verdict is not the expected one" 1 "refuted \\[[0-9]+\\] !"
  classify ${PROJECT_SOURCE_DIR}/tests/proofs/inputs/wrong.mcv)
mathc_cli_test("classify of a suite that does not parse names file, line and column" 2
  "unclosed.mcv:6:18: error: expected '\\)' to close '\\(', got '=='" classify ${PROJECT_SOURCE_DIR}/tests/proofs/inputs/unclosed.mcv)
mathc_cli_test("classify --help explains the cells" 0 "ROW.PROPERTY" classify --help)

# `pi` reaches the symbolic backend as Pi, not as a double: a literal that happens to equal pi's double is not Pi.
mathc_cli_test("expand: pi is Pi" 0 "^\\[0\\] = k\\*Pi$" expand "pi*k" --vars "k : real")
mathc_cli_test("expand: a literal equal to pi's double is that rational" 0 "^\\[0\\] = 3141592653589793\\*k/1000000000000000$"
  expand "3.141592653589793*k" --vars "k : real")

# A component in lowest terms, as SymPy's cancel(): unitV(U)^V^unitV(U)° is V0 in its scalar part, not d*V0/d; a
# component that shares only a factor with d is over what is left of it.
mathc_cli_test("expand writes a component that d divides whole" 0 "^\\[0\\] = V0$"
  expand "unitV(U)^V^unitV(U)°" --vars "U V : quat")
mathc_cli_test("expand writes a component over what is left of d" 0 "^\\[0\\] = U0/\\(U0-U1\\)$"
  expand "[U(0)*(U(0)+U(1))/(U(0)^2-U(1)^2) U(0)/(U(0)^2-U(1)^2)]" --vars "U : quat")
