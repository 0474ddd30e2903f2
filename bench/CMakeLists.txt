# Google Benchmark timings (found at the top level).
add_executable(bench_smith bench_smith.cpp)
target_link_libraries(bench_smith PRIVATE mf_smith benchmark::benchmark)

add_executable(bench_flutter bench_flutter.cpp)
target_link_libraries(bench_flutter PRIVATE mf_run benchmark::benchmark)

add_executable(bench_studies bench_studies.cpp)
target_link_libraries(bench_studies PRIVATE mf_run benchmark::benchmark)
target_compile_definitions(bench_studies PRIVATE MF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(bench_forced bench_forced.cpp)
target_link_libraries(bench_forced PRIVATE mf_run benchmark::benchmark)

add_executable(bench_strips bench_strips.cpp)
target_link_libraries(bench_strips PRIVATE mf_run benchmark::benchmark)

# The per-item cost of the MPI distribution (run it under mpirun -np 2).
add_executable(bench_distributed bench_distributed.cpp)
target_link_libraries(bench_distributed PRIVATE mf_run benchmark::benchmark)
