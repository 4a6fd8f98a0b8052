# Benchmarks (Google Benchmark). Run: build/bench/hexafly_bench --benchmark_repetitions=9
add_executable(hexafly_bench bench_controller.cpp bench_simulation.cpp)
target_link_libraries(hexafly_bench PRIVATE hexcore hexphys benchmark::benchmark hexafly_options)
