# Install rules and the exported CMake package `discern`.
#
#   cmake --install build --prefix /opt/discern
#
# installs the libraries (discern_core, discern_lp, and the later ones when they exist), their
# public headers under include/discern/<folder>/ (so that `#include "lp/solver.hpp"` works with
# include/discern on the include path, as in the build tree), the `discern` program, and
# lib/cmake/discern/{discernConfig,discernConfigVersion,discernTargets}.cmake with the
# FindSuiteSparse module beside them. Downstream:
#
#   find_package(discern 0.1 REQUIRED)            # or: COMPONENTS lp
#   target_link_libraries(app PRIVATE discern::lp)
include(CMakePackageConfigHelpers)

set(DISCERN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/discern" CACHE STRING
    "Where discernConfig.cmake is installed, relative to the prefix")

# One library per folder, in dependency order; folders without a target yet are skipped.
set(DISCERN_EXPORTED_COMPONENTS "")
set(_discern_install_targets "")
foreach(_component IN ITEMS core lp milp abstraction discrimination)
  if(TARGET discern_${_component})
    set_target_properties(discern_${_component} PROPERTIES EXPORT_NAME ${_component})
    list(APPEND _discern_install_targets discern_${_component})
    list(APPEND DISCERN_EXPORTED_COMPONENTS ${_component})
    install(DIRECTORY "${PROJECT_SOURCE_DIR}/${_component}/"
            DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/discern/${_component}"
            COMPONENT development
            FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
  endif()
endforeach()

install(TARGETS ${_discern_install_targets}
  EXPORT discernTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/discern")

install(EXPORT discernTargets
  NAMESPACE discern::
  FILE discernTargets.cmake
  DESTINATION "${DISCERN_INSTALL_CMAKEDIR}"
  COMPONENT development)

configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/discernConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/discernConfig.cmake"
  INSTALL_DESTINATION "${DISCERN_INSTALL_CMAKEDIR}")
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/discernConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)

install(FILES
  "${PROJECT_BINARY_DIR}/discernConfig.cmake"
  "${PROJECT_BINARY_DIR}/discernConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/FindSuiteSparse.cmake"
  DESTINATION "${DISCERN_INSTALL_CMAKEDIR}"
  COMPONENT development)

install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" "${PROJECT_SOURCE_DIR}/README.md"
  DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT runtime OPTIONAL)
