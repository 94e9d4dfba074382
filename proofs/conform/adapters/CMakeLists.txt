# SPDX-License-Identifier: GPL-2.0-or-later
# The adapters `conform --adapter NAME` runs: plugins (MODULE libraries of the C interface in
# proofs/conform/mathc_conform.h) and programs of the line protocol. They go to lib/mathc-verify/adapters, in the
# build tree and installed alike, where the program looks for them beside itself (cli/cmd_conform.cpp).
set(adapter_dir ${PROJECT_BINARY_DIR}/lib/mathc-verify/adapters)
add_custom_target(mathc-adapters)  # every adapter built here

function(mathc_adapter name)
  add_library(mathc-adapter-${name} MODULE ${ARGN})
  add_dependencies(mathc-adapters mathc-adapter-${name})
  target_include_directories(mathc-adapter-${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(mathc-adapter-${name} PRIVATE -Wall -Wextra $<$<BOOL:${MATHC_WERROR}>:-Werror>)
  set_target_properties(mathc-adapter-${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${adapter_dir})
  # A plugin that calls nothing of libc still names it, as Debian wants of a shared object (lintian:
  # library-not-linked-against-libc); --as-needed would drop it.
  target_link_options(mathc-adapter-${name} PRIVATE "LINKER:--no-as-needed")
  target_link_libraries(mathc-adapter-${name} PRIVATE c)
  if(MATHC_INSTALL)
    install(TARGETS mathc-adapter-${name} LIBRARY DESTINATION lib/mathc-verify/adapters)
  endif()
endfunction()

mathc_adapter(eigen eigen.cpp)
target_link_libraries(mathc-adapter-eigen PRIVATE Eigen3::Eigen)

# Boost.Math is header-only: the adapter is built where its headers are (Debian: libboost-dev).
find_package(Boost 1.70 QUIET)
if(Boost_FOUND)
  mathc_adapter(boost boost.cpp)
  target_link_libraries(mathc-adapter-boost PRIVATE Boost::headers)
else()
  message(STATUS "Boost not found (Debian: libboost-dev): no adapter boost")
endif()

file(MAKE_DIRECTORY ${adapter_dir})
configure_file(sympy_adapter.py ${adapter_dir}/sympy_adapter.py COPYONLY)
if(MATHC_INSTALL)
  install(PROGRAMS sympy_adapter.py DESTINATION lib/mathc-verify/adapters)
  install(FILES ../mathc_conform.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mathc COMPONENT dev)
endif()
