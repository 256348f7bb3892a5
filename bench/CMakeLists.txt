find_package(benchmark REQUIRED)

# Micro-benchmarks of the simulator; whole-run figures come from `autoscan bench physics`.
add_executable(autoscan_sim_bench sim_bench.cpp)
target_link_libraries(autoscan_sim_bench PRIVATE autoscan::sim benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(autoscan_sim_bench PRIVATE AUTOSCAN_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
autoscan_set_compile_options(autoscan_sim_bench)

# Micro-benchmarks of planner stages: tour sizes, GHPR, box counting.
add_executable(autoscan_planner_bench planner_bench.cpp)
target_link_libraries(autoscan_planner_bench PRIVATE autoscan::planner benchmark::benchmark benchmark::benchmark_main)
autoscan_set_compile_options(autoscan_planner_bench)
