find_package(benchmark REQUIRED)
# step_glibc.cc: the same step compiled with glibc's functions, for the side-by-side figures (docs/maneuvering.md)
add_executable(bench_step bench_step.cc step_glibc.cc)
target_link_libraries(bench_step PRIVATE shipsim_config shipsim_analysis benchmark::benchmark)
target_link_libraries(bench_step PRIVATE shipsim_source_dir)

# The reduced-order seakeeping's tick cost against the bare MMG step (docs/seakeeping.md). Not a test.
add_executable(bench_seakeeping bench_seakeeping.cc)
target_link_libraries(bench_seakeeping PRIVATE shipsim_config shipsim_rt_core benchmark::benchmark)
target_link_libraries(bench_seakeeping PRIVATE shipsim_source_dir)

add_executable(bench_n2k bench_n2k.cc)
target_link_libraries(bench_n2k PRIVATE shipsim_io benchmark::benchmark)
add_executable(bench_loop bench_loop.cc)
target_link_libraries(bench_loop PRIVATE shipsim_config shipsim_rt_core benchmark::benchmark)
target_link_libraries(bench_loop PRIVATE shipsim_source_dir)

# A console that only measures ShipState latency, for bench/dds_latency.sh (docs/dds.md, "Benchmark: latency and
# tick cost"). Not a test.
add_executable(dds_latency_probe dds_latency_probe.cc)
target_link_libraries(dds_latency_probe PRIVATE shipsim_bridge)
# The simulated peers and the measuring console of bench/dds_fleet.sh (docs/dds.md, "A 20-ship exercise")
add_executable(dds_fleet_probe dds_fleet_probe.cc)
target_link_libraries(dds_fleet_probe PRIVATE shipsim_bridge)

# The Rankine panel solver: assembly, LU, one time step against the LU and memory-streaming floors
# measured in the same run (docs/seakeeping.md, "Benchmark"). Not a test.
add_executable(bench_panel bench_panel.cc)
target_link_libraries(bench_panel PRIVATE shipsim_panel)

# The S-175's mean drift at one frequency and heading: set-up, stepping to periodic, analysis, beside the LU and
# product floors of the same N (docs/seakeeping.md, "Benchmark: the drift at one frequency"). Not a test.
add_executable(bench_drift bench_drift.cc)
target_link_libraries(bench_drift PRIVATE shipsim_panel shipsim_config)
target_link_libraries(bench_drift PRIVATE shipsim_source_dir)
# The panel solver at forward speed: wall time per simulated second for the S-175 at Fn 0.15 against the step
# floor measured in the same run (docs/forward_speed.md, "Benchmark"). Not a test.
add_executable(bench_speed bench_speed.cc)
target_link_libraries(bench_speed PRIVATE shipsim_panel shipsim_config)
target_link_libraries(bench_speed PRIVATE shipsim_source_dir)
# The drift's convergence table on the exact cylinder (docs/seakeeping.md, "Convergence of the drift"). Not a test.
add_executable(drift_convergence drift_convergence.cc)
target_link_libraries(drift_convergence PRIVATE shipsim_panel)
