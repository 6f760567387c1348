# FindSuiteSparse: locate the permissive/LGPL parts of SuiteSparse (KLU, AMD, COLAMD, BTF and
# SuiteSparse_config). Debian's SuiteSparse 5 ships no CMake config files, so this module looks for
# the headers and libraries directly. GPL components (UMFPACK, CHOLMOD modules) are never searched.
#
# Imported targets: SuiteSparse::KLU, SuiteSparse::AMD, SuiteSparse::COLAMD, SuiteSparse::BTF,
#                   SuiteSparse::Config
include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_INCLUDE_DIR NAMES klu.h PATH_SUFFIXES suitesparse)

set(_ss_components Config KLU AMD COLAMD BTF)
set(_ss_lib_Config suitesparseconfig)
set(_ss_lib_KLU klu)
set(_ss_lib_AMD amd)
set(_ss_lib_COLAMD colamd)
set(_ss_lib_BTF btf)

set(_ss_required SuiteSparse_INCLUDE_DIR)
foreach(_c IN LISTS _ss_components)
  find_library(SuiteSparse_${_c}_LIBRARY NAMES ${_ss_lib_${_c}})
  if(SuiteSparse_${_c}_LIBRARY)
    set(SuiteSparse_${_c}_FOUND TRUE)
  endif()
  list(APPEND _ss_required SuiteSparse_${_c}_LIBRARY)
endforeach()

find_package_handle_standard_args(SuiteSparse REQUIRED_VARS ${_ss_required} HANDLE_COMPONENTS)

if(SuiteSparse_FOUND)
  foreach(_c IN LISTS _ss_components)
    if(NOT TARGET SuiteSparse::${_c})
      add_library(SuiteSparse::${_c} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_c} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
    endif()
  endforeach()
  set_property(TARGET SuiteSparse::KLU APPEND PROPERTY INTERFACE_LINK_LIBRARIES
    SuiteSparse::AMD SuiteSparse::COLAMD SuiteSparse::BTF SuiteSparse::Config)
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR)
