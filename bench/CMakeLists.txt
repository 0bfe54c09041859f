add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE ewhflex_engine benchmark::benchmark)
add_executable(bench_runs bench_runs.cpp)
target_link_libraries(bench_runs PRIVATE ewhflex_engine benchmark::benchmark)
