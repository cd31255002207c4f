# Micro-benchmarks of the hot loops (Google Benchmark, Debian's libbenchmark-dev). Not registered with
# ctest: timings never go into tests. Run build/release/tests/bench/pfsph_hot_loops (docs/performance.md).
add_executable(pfsph_hot_loops hot_loops_bench.cpp)
target_link_libraries(pfsph_hot_loops PRIVATE pfsph::sph pfsph::wall benchmark::benchmark)
pfsph_project_options(pfsph_hot_loops)

# The machine's yardstick for scripts/perf_guard.py: a pair loop sharing no code with pfsph.
add_executable(pfsph_pair_yardstick pair_yardstick.cpp)
pfsph_project_options(pfsph_pair_yardstick)
