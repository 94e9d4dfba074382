# SPDX-License-Identifier: GPL-2.0-or-later
# mathc-verify: the Math-c quaternion algebra, numeric (Eigen) and symbolic (GiNaC), checked against itself.
cmake_minimum_required(VERSION 3.19)
project(mathc-verify VERSION 0.1.0 LANGUAGES C CXX)  # C: the bridge to Calcium, whose headers are C only

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "in-source builds are not supported: use cmake -S . -B build")
endif()

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(MATHC_MASTER_PROJECT ON)
else()
  set(MATHC_MASTER_PROJECT OFF)
endif()

option(MATHC_BUILD_TESTS "Build the Catch2 tests and register them with CTest." ${MATHC_MASTER_PROJECT})
option(MATHC_WERROR "Treat compiler warnings as errors." OFF)
option(MATHC_INSTALL "Generate the install target, the CMake package and the pkg-config files." ${MATHC_MASTER_PROJECT})
option(MATHC_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench." ${MATHC_MASTER_PROJECT})
option(MATHC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer." OFF)
option(MATHC_PCH "Precompile the heavy dependency headers (the sanitizer build uses it to build in half the time)." OFF)
option(MATHC_FUZZ "Build the libFuzzer target in tests/fuzz (clang; implies MATHC_SANITIZE)." OFF)
option(MATHC_NUMERIC_ONLY "Build and install only mathc::lang and mathc::core, the numeric algebra: Eigen is all they need."
       OFF)
if(MATHC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MATHC_FUZZ needs clang: cmake -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "
                        "(Debian: clang, libclang-rt-14-dev)")
  endif()
  set(MATHC_SANITIZE ON)
endif()

if(MATHC_MASTER_PROJECT AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type." FORCE)
endif()
# RelWithDebInfo's debug information without GCC's tracking of variables' locations and its statement
# frontiers: the line tables, types, functions and so backtraces stay, and most of what -g costs is gone
# (proofs/prove/prove.cpp: 10.3 s with them, 8.3 s without, 7.2 s with no -g; .ci/main's build 221 s, 185 s).
# A Debug build has it all.
set(gnu_source "$<OR:$<COMPILE_LANG_AND_ID:CXX,GNU>,$<COMPILE_LANG_AND_ID:C,GNU>>")
add_compile_options("$<$<AND:$<CONFIG:RelWithDebInfo>,${gnu_source}>:-fno-var-tracking;-gno-statement-frontiers>")

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# Dependencies come from Debian's packages; each failure names the package that provides it.
find_package(Eigen3 3.3 NO_MODULE QUIET)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen3 not found: install the Debian package libeigen3-dev")
endif()
if(NOT MATHC_NUMERIC_ONLY)
  find_package(PkgConfig QUIET)
  if(NOT PKG_CONFIG_FOUND)
    message(FATAL_ERROR "pkg-config not found: install the Debian package pkg-config")
  endif()
  pkg_check_modules(CLN QUIET IMPORTED_TARGET cln)
  if(NOT CLN_FOUND)
    message(FATAL_ERROR "CLN not found: install the Debian package libcln-dev")
  endif()
  pkg_check_modules(GINAC QUIET IMPORTED_TARGET ginac)
  if(NOT GINAC_FOUND)
    message(FATAL_ERROR "GiNaC not found: install the Debian package libginac-dev")
  endif()
  # FLINT's multivariate polynomials, for the gcds and factors of proofs (proofs/prove/polynomial.hpp); Arb's balls and
  # Calcium's exact numbers, for the certified decisions about constants (symbolic/certified.hpp). Debian ships
  # no CMake package or .pc file for them: cmake/FindFLINT.cmake makes FLINT::FLINT, FLINT::Arb, FLINT::Calcium.
  find_package(FLINT QUIET COMPONENTS Arb Calcium)
  if(NOT TARGET FLINT::FLINT)
    message(FATAL_ERROR "FLINT not found: install the Debian package libflint-dev")
  endif()
  if(NOT TARGET FLINT::Arb)
    message(FATAL_ERROR "Arb not found: install the Debian package libflint-arb-dev")
  endif()
  if(NOT TARGET FLINT::Calcium)
    message(FATAL_ERROR "Calcium not found: install the Debian package libcalcium-dev")
  endif()
endif()
if(MATHC_BUILD_TESTS)
  find_package(Catch2 2.13 QUIET)
  if(NOT Catch2_FOUND)
    message(FATAL_ERROR "Catch2 2.13 not found: install the Debian package catch2")
  endif()
endif()

# mathc_precompile(TARGET HEADER...): with MATHC_PCH, HEADERs (the dependencies' heavy headers) are precompiled for
# TARGET. Off by default, so that the ordinary build still finds an #include that a file forgot.
function(mathc_precompile target)
  if(MATHC_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# Warnings and sanitizers for every target of this project.
function(mathc_setup_target target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra $<$<BOOL:${MATHC_WERROR}>:-Werror>)
  if(MATHC_SANITIZE)
    # float-cast-overflow is not part of `undefined` in GCC; no recovery, so that any report fails the test.
    set(sanitizers -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
    target_compile_options(${target} PRIVATE ${sanitizers} -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC ${sanitizers})
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_link_libraries(${target} PRIVATE mathc_lsan_static_init)
    endif()
  endif()
  if(MATHC_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

if(MATHC_SANITIZE)
  # What the shared libraries allocate before main is not a leak of ours (tests/sanitize/static_init.cpp).
  add_library(mathc_lsan_static_init OBJECT tests/sanitize/static_init.cpp)
endif()

# Two install components, a package each: `program` (the default: the program, its data, docs, man page,
# completions and adapters) and `dev` (headers, libraries, the CMake package, the .pc files).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME program)
add_subdirectory(core)
if(NOT MATHC_NUMERIC_ONLY)
  add_subdirectory(symbolic)
  add_subdirectory(proofs)
  add_subdirectory(cli)
  # What the README's main job (.ci/main) runs, and `cmake --install` after it: the program, the adapters its
  # docs' transcripts use, the man page; not the tests, which .ci/run builds.
  add_custom_target(main-job)
  add_dependencies(main-job mathc-verify mathc-adapters)
  if(TARGET mathc_man)
    add_dependencies(main-job mathc_man)
  endif()
endif()

# Installed: the program, the libraries with their headers (under include/mathc, as core/quat.hpp, and the façade
# include/mathc/mathc.hpp), the suites and variants, the docs and their examples, the man page and the bash, zsh
# and fish completions, a CMake package and pkg-config files.
# find_package(mathc) gives mathc::lang, mathc::core, mathc::symbolic and mathc::proofs, the dependencies of the
# COMPONENTS asked for found by mathc-config.cmake; pkg-config gives mathc (all four) and mathc-core (the numeric algebra). A numeric-only
# build installs mathc::lang and mathc::core, their headers, mathc-core.pc, and a package that needs only Eigen.
if(MATHC_INSTALL)
  include(CMakePackageConfigHelpers)
  set(mathc_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mathc)
  # The .pc files name their prefix relative to where they are: the installed tree can be moved, or packaged.
  set(mathc_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  file(RELATIVE_PATH mathc_pc_to_prefix /prefix/${mathc_pc_dir} /prefix)
  # Libraries built with the sanitizers need them at the link of whatever uses them.
  set(mathc_pc_link_options "")
  if(MATHC_SANITIZE)
    set(mathc_pc_link_options " -fsanitize=address,undefined,float-cast-overflow")
  endif()
  set(mathc_libraries mathc_lang mathc_core)
  set(mathc_header_dirs core)
  if(NOT MATHC_NUMERIC_ONLY)
    list(APPEND mathc_libraries mathc_symbolic mathc_proofs)
    list(APPEND mathc_header_dirs symbolic proofs)
  endif()
  install(TARGETS ${mathc_libraries} EXPORT mathc-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  foreach(dir IN LISTS mathc_header_dirs)
    install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mathc/${dir} COMPONENT dev
            FILES_MATCHING PATTERN "*.hpp" PATTERN "*.inc")  # core/lang/builtins.inc, which the headers include
  endforeach()
  if(NOT MATHC_NUMERIC_ONLY)
    install(TARGETS mathc-verify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    # <mathc/mathc.hpp>: the embedding façade (docs/api.md).
    install(FILES proofs/api/mathc.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mathc COMPONENT dev)
    # The data, all of it: the suites (*.mcv) and variants/.
    install(DIRECTORY proofs/suites/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mathc-verify/proofs)
    # The docs, with docs/examples/, the suites their commands run (share/doc/mathc-verify/examples, Debian's place).
    install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
    install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
    # The completions, where each shell looks for them.
    install(FILES cli/mathc-verify.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
            RENAME mathc-verify)
    install(FILES cli/mathc-verify.zsh-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions
            RENAME _mathc-verify)
    install(FILES cli/mathc-verify.fish DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
    # pkg-config, the whole library: static archives, so FLINT and GMP, which proofs links, are named too.
    configure_file(cli/mathc.pc.in ${PROJECT_BINARY_DIR}/mathc.pc @ONLY)
    install(FILES ${PROJECT_BINARY_DIR}/mathc.pc DESTINATION ${mathc_pc_dir} COMPONENT dev)
    # mathc-config.cmake finds FLINT, Arb and Calcium with the module beside it, installed or in the build tree.
    install(FILES cmake/FindFLINT.cmake DESTINATION ${mathc_cmake_dir} COMPONENT dev)
    configure_file(cmake/FindFLINT.cmake ${PROJECT_BINARY_DIR}/FindFLINT.cmake COPYONLY)
  endif()
  configure_file(core/mathc-core.pc.in ${PROJECT_BINARY_DIR}/mathc-core.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/mathc-core.pc DESTINATION ${mathc_pc_dir} COMPONENT dev)

  # The CMake package, as fmt's: mathc-config.cmake from its template, a version file, and the targets, installed
  # and exported from the build tree (find_package(mathc) with -Dmathc_DIR=BUILD).
  configure_package_config_file(cmake/mathc-config.cmake.in ${PROJECT_BINARY_DIR}/mathc-config.cmake
    INSTALL_DESTINATION ${mathc_cmake_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/mathc-config-version.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/mathc-config.cmake ${PROJECT_BINARY_DIR}/mathc-config-version.cmake
    DESTINATION ${mathc_cmake_dir} COMPONENT dev)
  install(EXPORT mathc-targets NAMESPACE mathc:: DESTINATION ${mathc_cmake_dir} COMPONENT dev)
  export(EXPORT mathc-targets NAMESPACE mathc:: FILE ${PROJECT_BINARY_DIR}/mathc-targets.cmake)
  # What build trees configured before held instead: find_package() would take mathcConfig.cmake first.
  file(REMOVE ${PROJECT_BINARY_DIR}/mathcConfig.cmake ${PROJECT_BINARY_DIR}/mathcConfigVersion.cmake)

  if(NOT MATHC_NUMERIC_ONLY)
    include(cmake/debian.cmake)
  endif()
endif()

if(MATHC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MATHC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MATHC_BUILD_BENCHMARKS AND NOT MATHC_NUMERIC_ONLY)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(tests/bench)
  else()
    message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): tests/bench is not built")
  endif()
endif()
