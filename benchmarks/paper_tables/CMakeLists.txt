# Added to the build by benchmarks/CMakeLists.txt (when the apps library and discrimination exist).
add_executable(discern_paper_tables paper_tables.cpp)
target_link_libraries(discern_paper_tables PRIVATE discern_apps)
target_compile_options(discern_paper_tables PRIVATE -Wall -Wextra)
