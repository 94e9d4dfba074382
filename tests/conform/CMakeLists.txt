# SPDX-License-Identifier: GPL-2.0-or-later
# `conform`: plugins with and without deliberate bugs (reference_plugin.c), a program of the line protocol
# (hamilton_program.py), the library's tests and the command's.
set(plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
foreach(variant good sign large_k null order crash hang only_hamilton only_hamilton_large_k)
  add_library(conform-${variant} MODULE reference_plugin.c)
  target_include_directories(conform-${variant} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(conform-${variant} PRIVATE -Wall -Wextra $<$<BOOL:${MATHC_WERROR}>:-Werror>)
  target_link_libraries(conform-${variant} PRIVATE m)
  set_target_properties(conform-${variant} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${plugin_dir})
  if(NOT variant STREQUAL "good")
    string(TOUPPER ${variant} flag)
    if(variant STREQUAL "only_hamilton_large_k")
      set(flag ONLY_HAMILTON BUG_LARGE_K)
    elseif(NOT variant STREQUAL "only_hamilton")
      set(flag BUG_${flag})
    endif()
    target_compile_definitions(conform-${variant} PRIVATE ${flag})
  endif()
endforeach()

mathc_add_test(mathc_conform_tests conform
  LIBRARIES mathc::proofs
  SOURCES conform_test.cpp)
target_compile_definitions(mathc_conform_tests PRIVATE MATHC_TEST_PLUGINS="${plugin_dir}"
                           MATHC_TEST_PROGRAM="${CMAKE_CURRENT_SOURCE_DIR}/hamilton_program.py")
add_dependencies(mathc_conform_tests conform-good conform-sign conform-large_k conform-null conform-order
                 conform-crash conform-hang conform-only_hamilton conform-only_hamilton_large_k)

# The command, through the real binary.
set(conform_checks usage plugin only_hamilton replay formats program adapters suites isolation)
if(MATHC_SYMPY AND TARGET mathc-adapter-boost)
  list(APPEND conform_checks table)
endif()
foreach(case ${conform_checks})
  add_test(NAME "mathc-verify: conform: ${case}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conform.sh $<TARGET_FILE:mathc-verify> ${plugin_dir}
                   ${PROJECT_SOURCE_DIR} ${case})
endforeach()
