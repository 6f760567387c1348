# apps/: the single `discern` executable. Each subcommand lives in its own file
# (solve_command.cpp; later detect, abstract, intent) and registers itself in main.cpp.
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)

add_executable(discern
  main.cpp
  solve_command.cpp
  solution_writer.cpp
  abstract_command.cpp
  abstraction_json.cpp)
target_link_libraries(discern PRIVATE
  discern_abstraction discern_milp discern_lp discern_core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt-header-only)
# Start-up time counts for a command-line solver run once per file: with the C++ runtime linked
# statically and fmt header-only the loader maps and relocates fewer shared objects.
target_link_options(discern PRIVATE -static-libstdc++ -static-libgcc)
target_compile_definitions(discern PRIVATE DISCERN_VERSION="${PROJECT_VERSION}")
target_compile_options(discern PRIVATE -Wall -Wextra)

install(TARGETS discern RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
