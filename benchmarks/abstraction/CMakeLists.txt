# Added to the build by benchmarks/CMakeLists.txt with:
#   if(TARGET discern_abstraction)
#     add_subdirectory(abstraction)
#   endif()
add_executable(discern_abstraction_bench abstraction_bench.cpp shift_study.cpp)
target_link_libraries(discern_abstraction_bench PRIVATE discern_abstraction CLI11::CLI11)
target_compile_options(discern_abstraction_bench PRIVATE -Wall -Wextra)
