# Added to the build by benchmarks/CMakeLists.txt (when the apps library and discrimination exist).
add_executable(discern_identify_bench identify_bench.cpp)
target_link_libraries(discern_identify_bench PRIVATE discern_apps)
target_compile_options(discern_identify_bench PRIVATE -Wall -Wextra)
