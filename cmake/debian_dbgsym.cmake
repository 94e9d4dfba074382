# SPDX-License-Identifier: GPL-2.0-or-later
# cmake/debian_dbgsym.cmake: run by cpack after packaging (CPACK_POST_BUILD_SCRIPTS), it mends the -dbgsym .ddeb
# that CPackDeb makes, as Debian wants every package: CMake's md5sums there name the files by their absolute
# path in the staging folder (lintian: md5sums-lists-nonexistent-file), and the package has no copyright file
# and no changelog. The .ddeb is unpacked, given its program's doc folder, its md5sums written anew, and packed
# again.
# The packages, where cpack made them, before it copies them out.
set(ddebs "${CPACK_PACKAGE_FILES}")
list(FILTER ddebs INCLUDE REGEX "\\.ddeb$")
foreach(ddeb IN LISTS ddebs)
  set(root "${CPACK_PACKAGE_DIRECTORY}/_dbgsym_mended")
  file(REMOVE_RECURSE "${root}")
  execute_process(COMMAND dpkg-deb -R "${ddeb}" "${root}" RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "dpkg-deb -R ${ddeb} failed")
  endif()
  execute_process(COMMAND dpkg-deb -f "${ddeb}" Package OUTPUT_VARIABLE package OUTPUT_STRIP_TRAILING_WHITESPACE)
  # As debhelper makes them: the doc folder a link to that of the package whose symbols these are, which the
  # -dbgsym package depends on.
  string(REGEX REPLACE "-dbgsym$" "" program "${package}")
  file(MAKE_DIRECTORY "${root}/usr/share/doc")
  file(CREATE_LINK "${program}" "${root}/usr/share/doc/${package}" SYMBOLIC)
  execute_process(COMMAND sh -c "find usr -type f -print0 | LC_ALL=C sort -z | xargs -0 md5sum > DEBIAN/md5sums"
                  WORKING_DIRECTORY "${root}" RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "md5sum over ${root} failed")
  endif()
  # xz at its fastest preset: 69 MB of symbols in 1.7 s and 17 MB, where dpkg-deb's default (xz -6) took 12 s
  # for 14.6 MB, the longest step of cpack.
  execute_process(COMMAND dpkg-deb --root-owner-group -Zxz -z1 -b "${root}" "${ddeb}" OUTPUT_QUIET
                  RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "dpkg-deb -b ${root} failed")
  endif()
  file(REMOVE_RECURSE "${root}")
endforeach()
