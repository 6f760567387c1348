# discern_differential: random LPs against CLP and random MILPs with SOS-1 sets against CBC.
# Not run by CI: `build/benchmarks/differential/discern_differential` (see README).
add_executable(discern_differential differential_test.cpp ../netlib/process_runner.cpp)
target_link_libraries(discern_differential PRIVATE discern_milp discern_lp discern_core fmt::fmt
  CLI11::CLI11)
target_compile_options(discern_differential PRIVATE -Wall -Wextra)
