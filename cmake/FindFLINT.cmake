# SPDX-License-Identifier: GPL-2.0-or-later
# FindFLINT.cmake: FLINT, and with COMPONENTS Arb and Calcium the libraries built on it, as imported targets:
#   FLINT::FLINT    libflint, with GMP (FLINT's inline functions call GMP's)
#   FLINT::Arb      libflint-arb (Debian's name) or libarb, with FLINT::FLINT
#   FLINT::Calcium  libcalcium, with FLINT::Arb
# Debian ships no CMake package and no .pc file for any of them; FLINT 3 merged Arb and Calcium into libflint,
# hence one module. Installed beside mathc-config.cmake, which finds them for the libraries that link them.
include(FindPackageHandleStandardArgs)

find_path(FLINT_INCLUDE_DIR flint/fmpz_mpoly_factor.h)
find_library(FLINT_LIBRARY flint)
find_library(FLINT_GMP_LIBRARY gmp)
mark_as_advanced(FLINT_INCLUDE_DIR FLINT_LIBRARY FLINT_GMP_LIBRARY)

if("Arb" IN_LIST FLINT_FIND_COMPONENTS OR "Calcium" IN_LIST FLINT_FIND_COMPONENTS)
  find_path(FLINT_Arb_INCLUDE_DIR arb.h)
  find_library(FLINT_Arb_LIBRARY NAMES flint-arb arb)
  mark_as_advanced(FLINT_Arb_INCLUDE_DIR FLINT_Arb_LIBRARY)
  if(FLINT_Arb_INCLUDE_DIR AND FLINT_Arb_LIBRARY)
    set(FLINT_Arb_FOUND TRUE)
  endif()
endif()
if("Calcium" IN_LIST FLINT_FIND_COMPONENTS)
  find_path(FLINT_Calcium_INCLUDE_DIR ca.h PATH_SUFFIXES calcium)
  find_library(FLINT_Calcium_LIBRARY calcium)
  mark_as_advanced(FLINT_Calcium_INCLUDE_DIR FLINT_Calcium_LIBRARY)
  if(FLINT_Calcium_INCLUDE_DIR AND FLINT_Calcium_LIBRARY AND FLINT_Arb_FOUND)
    set(FLINT_Calcium_FOUND TRUE)
  endif()
endif()

find_package_handle_standard_args(FLINT REQUIRED_VARS FLINT_LIBRARY FLINT_INCLUDE_DIR FLINT_GMP_LIBRARY
  HANDLE_COMPONENTS)

# Each target exists when its library was found, whether or not every component asked for was: the caller can
# say which one is missing.
if(FLINT_LIBRARY AND FLINT_INCLUDE_DIR AND FLINT_GMP_LIBRARY AND NOT TARGET FLINT::FLINT)
  add_library(FLINT::FLINT UNKNOWN IMPORTED)
  set_target_properties(FLINT::FLINT PROPERTIES IMPORTED_LOCATION ${FLINT_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${FLINT_INCLUDE_DIR} INTERFACE_LINK_LIBRARIES ${FLINT_GMP_LIBRARY})
endif()
if(TARGET FLINT::FLINT AND FLINT_Arb_FOUND AND NOT TARGET FLINT::Arb)
  add_library(FLINT::Arb UNKNOWN IMPORTED)
  set_target_properties(FLINT::Arb PROPERTIES IMPORTED_LOCATION ${FLINT_Arb_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${FLINT_Arb_INCLUDE_DIR} INTERFACE_LINK_LIBRARIES FLINT::FLINT)
endif()
if(TARGET FLINT::Arb AND FLINT_Calcium_FOUND AND NOT TARGET FLINT::Calcium)
  add_library(FLINT::Calcium UNKNOWN IMPORTED)
  set_target_properties(FLINT::Calcium PROPERTIES IMPORTED_LOCATION ${FLINT_Calcium_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${FLINT_Calcium_INCLUDE_DIR} INTERFACE_LINK_LIBRARIES FLINT::Arb)
endif()
