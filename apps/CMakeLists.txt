# apps/: the single `discern` executable. Each subcommand lives in its own file
# (solve_command.cpp, abstract_command.cpp, ...) and registers itself in main.cpp.
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)

# Everything but main.cpp is the library discern_apps (subcommands, JSON formats, report
# writers), so tests can link the same code the program runs. New files join by the glob.
file(GLOB DISCERN_APPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/intent/*.cpp)
list(REMOVE_ITEM DISCERN_APPS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(discern_apps STATIC ${DISCERN_APPS_SOURCES})
set(_apps_layers)
foreach(layer discern_discrimination discern_abstraction discern_milp)
  if(TARGET ${layer})
    list(APPEND _apps_layers ${layer})
  endif()
endforeach()
target_link_libraries(discern_apps PUBLIC
  ${_apps_layers} discern_lp discern_core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt-header-only
  Threads::Threads)
target_include_directories(discern_apps PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(discern_apps PRIVATE DISCERN_VERSION="${PROJECT_VERSION}")
target_compile_options(discern_apps PRIVATE -Wall -Wextra)

add_executable(discern main.cpp)
# The layers are named again here so that the SuiteSparse archives below follow them on the link
# line (a static archive only resolves symbols of the objects before it).
target_link_libraries(discern PRIVATE discern_apps ${_apps_layers} discern_lp discern_core)
# Start-up time counts for a command-line solver run once per file: with the C++ runtime linked
# statically and fmt header-only the loader maps and relocates fewer shared objects.
target_link_options(discern PRIVATE -static-libstdc++ -static-libgcc)

# The same for SuiteSparse: the program (not the libraries, which embedders link as they like)
# takes the static archives when Debian ships them, which saves about 1 ms of loader time per run
# (five shared objects). KLU is LGPL-2.1+: a static link is allowed since discern's whole source
# is available to relink against a modified KLU (LGPL-2.1 section 6). The archives follow the
# discern libraries on the link line, so they resolve the KLU symbols; --as-needed then drops the
# shared copies from the program's dependencies.
option(DISCERN_STATIC_SUITESPARSE_CLI "Link SuiteSparse (and zlib) statically into the discern program" ON)
if(DISCERN_STATIC_SUITESPARSE_CLI)
  set(_ss_archives)
  foreach(_lib klu amd colamd btf suitesparseconfig)
    find_library(DISCERN_${_lib}_ARCHIVE NAMES lib${_lib}.a)
    if(DISCERN_${_lib}_ARCHIVE)
      list(APPEND _ss_archives ${DISCERN_${_lib}_ARCHIVE})
    endif()
  endforeach()
  list(LENGTH _ss_archives _ss_count)
  # zlib (zlib license) likewise.
  find_library(DISCERN_z_ARCHIVE NAMES libz.a)
  if(_ss_count EQUAL 5)
    target_link_libraries(discern PRIVATE ${_ss_archives})
    if(DISCERN_z_ARCHIVE)
      target_link_libraries(discern PRIVATE ${DISCERN_z_ARCHIVE})
    endif()
    target_link_options(discern PRIVATE -Wl,--as-needed)
  endif()
endif()
target_compile_definitions(discern PRIVATE DISCERN_VERSION="${PROJECT_VERSION}")
target_compile_options(discern PRIVATE -Wall -Wextra)

install(TARGETS discern RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
