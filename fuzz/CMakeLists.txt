# fuzz/: libFuzzer targets for the file readers, built only with -DDISCERN_FUZZ=ON and
# clang (scripts/fuzz.sh and scripts/sanitize.sh configure it). Each fuzz_<name>.cpp is one
# target `fuzz_<name>`, found by the glob; its check lives in fuzz_<name>.hpp (shared with the
# regression test tests/apps/test_fuzz_regressions.cpp). Adding a reader: the two small files,
# seeds in scripts/fuzz.sh, one line in the regression test. Checks of apps/ code link discern_apps.
#
# The libraries whose code the readers run (core, abstraction, apps) are compiled with
# -fsanitize=fuzzer-no-link, which adds libFuzzer's coverage instrumentation; the other
# executables of the same build still link (the sanitizer runtime has default hooks).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DISCERN_FUZZ=ON needs clang (libFuzzer): use CXX=clang++-14")
endif()

foreach(lib discern_core discern_abstraction discern_discrimination discern_apps)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()

file(GLOB DISCERN_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src IN LISTS DISCERN_FUZZ_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE discern_lp discern_core)
  foreach(layer discern_milp discern_abstraction discern_discrimination)
    if(TARGET ${layer})
      target_link_libraries(${name} PRIVATE ${layer})
    endif()
  endforeach()
  # A check of apps/ code (its header includes "apps/...") links discern_apps.
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.hpp _apps_includes REGEX "#include \"apps/")
  if(_apps_includes)
    target_link_libraries(${name} PRIVATE discern_apps)
  endif()
endforeach()
