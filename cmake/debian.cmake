# SPDX-License-Identifier: GPL-2.0-or-later
# cmake/debian.cmake: `cpack` in the build folder makes three .deb files, as Debian splits a program:
#   mathc-verify         the program, its suites, docs and examples, man page, completions and adapters
#   mathc-verify-dev     the headers, static libraries (without debug information), CMake package and .pc files,
#                        for a program of your own
#   mathc-verify-dbgsym  the program's debug symbols, /usr/lib/debug/.build-id/*.debug (the program is stripped)
# The program's dependencies are the Debian packages of the shared libraries it links (dpkg-shlibdeps, from
# dpkg-dev). tests/cli/package.sh builds them and holds them against lintian.
set(MATHC_DEB_MAINTAINER "mathc-verify developers <mathc-verify@example.org>" CACHE STRING
    "The Maintainer of the .deb packages, 'Name <address>': whoever builds them for others sets theirs")

# Each package's /usr/share/doc/PACKAGE/copyright, and the native package's changelog.gz, which Debian requires.
file(READ ${PROJECT_SOURCE_DIR}/cmake/copyright mathc_copyright)
string(REGEX REPLACE "^(#[^\n]*\n)+" "" mathc_copyright "${mathc_copyright}")
file(WRITE ${PROJECT_BINARY_DIR}/debian/copyright "${mathc_copyright}")
file(WRITE ${PROJECT_BINARY_DIR}/debian/changelog
  "mathc-verify (${PROJECT_VERSION}) unstable; urgency=medium\n\n"
  "  * Packaged by cpack from the sources of mathc-verify ${PROJECT_VERSION}.\n\n"
  " -- ${MATHC_DEB_MAINTAINER}  Thu, 24 Dec 2026 00:00:00 +0000\n")
execute_process(COMMAND gzip -9nc ${PROJECT_BINARY_DIR}/debian/changelog
                OUTPUT_FILE ${PROJECT_BINARY_DIR}/debian/changelog.gz)
install(FILES ${PROJECT_BINARY_DIR}/debian/copyright ${PROJECT_BINARY_DIR}/debian/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mathc-verify COMPONENT program EXCLUDE_FROM_ALL)
install(FILES ${PROJECT_BINARY_DIR}/debian/copyright ${PROJECT_BINARY_DIR}/debian/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mathc-verify-dev COMPONENT dev EXCLUDE_FROM_ALL)

set(CPACK_PACKAGE_NAME mathc-verify)
set(CPACK_PACKAGE_VENDOR "The mathc-verify developers")
set(CPACK_PACKAGE_CONTACT "${MATHC_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${MATHC_DEB_MAINTAINER}")
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL program dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION math)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# The program stripped, its symbols kept in a -dbgsym package (a .ddeb) by build id: CPackDeb strips what it
# extracts the symbols from, so CPACK_STRIP_FILES stays off.
set(CPACK_DEBIAN_DEBUGINFO_PACKAGE ON)
# The static libraries of the -dev package without their debug information, as Debian ships them.
set(CPACK_MATHC_STRIP "${CMAKE_STRIP}")
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/debian_static.cmake)
# CPackDeb's -dbgsym package lacks what Debian requires of every package; mended after packaging.
set(CPACK_POST_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/debian_dbgsym.cmake)

set(CPACK_DEBIAN_PROGRAM_PACKAGE_NAME mathc-verify)
set(CPACK_DEBIAN_PROGRAM_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PROGRAM_PACKAGE_RECOMMENDS python3-sympy)  # the sympy adapter of `conform`
# Each line prefixed with a space by CPackDeb, an empty one becoming " .": at most 79 columns each.
set(CPACK_DEBIAN_PROGRAM_PACKAGE_DEPENDS python3)  # the sympy adapter of `conform` is a python3 script
set(CPACK_DEBIAN_PROGRAM_DESCRIPTION [=[decide identities of the Math-c quaternion algebra
mathc-verify makes the quaternion algebra of the Math-c calculator executable
and checkable: the Hamilton product, the non-associative CB product,
conjugates, the two inverses, the complex-quaternion determinant, in a
default and a dual mode.

Given suites of identities, it proves each symbolically (GiNaC, FLINT) or
refutes it with an exact, shrunk counterexample, and reports as text, JSON or
JUnit. It also expands expressions to text, LaTeX or C, evaluates Math-c at a
prompt, and holds a user's own implementation of the operators against the
reference.]=])

set(CPACK_DEBIAN_DEV_PACKAGE_NAME mathc-verify-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "libeigen3-dev, libginac-dev, libcln-dev, nlohmann-json3-dev, libflint-dev, libflint-arb-dev, libcalcium-dev")
set(CPACK_DEBIAN_DEV_DESCRIPTION [=[Math-c quaternion algebra and identity prover - development files
The libraries of mathc-verify, static, with their headers, a CMake package
(find_package(mathc COMPONENTS core symbolic proofs)) and pkg-config files:
the numeric algebra over Eigen, the symbolic one over GiNaC, and the verdict
engine, with the facade <mathc/mathc.hpp> to evaluate Math-c, decide an
identity and expand an expression from a program of your own.]=])
include(CPack)
