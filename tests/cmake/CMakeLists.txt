# SPDX-License-Identifier: GPL-2.0-or-later
# mathc used by other CMake projects without installing it (tests/cmake/check.sh); the installed package is
# tested by tests/cli/install.sh, with the same consumer.
# The build tree's mathc-targets.cmake is written with the install rules.
if(MATHC_INSTALL)
  add_test(NAME "cmake: the build tree is used through mathc-targets.cmake"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check.sh build-tree ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
endif()
add_test(NAME "cmake: a subproject installs nothing and builds no tests"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check.sh subproject ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
