# SPDX-License-Identifier: GPL-2.0-or-later
# cmake/debian_static.cmake: run by cpack in its staging folder before packaging (CPACK_PRE_BUILD_SCRIPTS). The
# -dev package's static libraries lose their debug information, as Debian's dh_strip leaves static libraries
# (--strip-debug: their symbols stay, for linking). With it they were 195 MB and the package 30 MB, whose
# compression took most of cpack's time. `cmake --install` of a RelWithDebInfo build keeps them whole.
file(GLOB_RECURSE archives "${CPACK_TEMPORARY_DIRECTORY}/*.a")
foreach(archive IN LISTS archives)
  execute_process(COMMAND "${CPACK_MATHC_STRIP}" --strip-debug "${archive}" RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "${CPACK_MATHC_STRIP} --strip-debug ${archive} failed")
  endif()
endforeach()
