# Benchmarks (Google Benchmark). Run: build/bench/hexafly_bench --benchmark_repetitions=9
add_executable(hexafly_bench bench_controller.cpp bench_simulation.cpp)
target_link_libraries(hexafly_bench PRIVATE hexlab benchmark::benchmark hexafly_options)

# GUI frame-rate measurement (a plain Qt program; run it under xvfb-run).
add_executable(hexafly_bench_gui bench_gui.cpp)
target_link_libraries(hexafly_bench_gui PRIVATE hexgui hexafly_options)

# Seeking in a 1500 s recording: the 3D view and every plot redrawn (under xvfb-run).
add_executable(hexafly_bench_replay bench_replay.cpp)
target_link_libraries(hexafly_bench_replay PRIVATE hexgui hexafly_options)

# Wall time of a 1500 s `learn` run (plain program; takes ~25 s per run).
add_executable(hexafly_bench_learn bench_learn.cpp)
target_link_libraries(hexafly_bench_learn PRIVATE hexlab hexafly_options)

