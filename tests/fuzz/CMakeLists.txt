# libFuzzer targets (SHIPSIM_FUZZ=ON only; docs/fuzzing.md). One executable per target, fuzz_<name>, from
# <name>_fuzz.cc; the seed corpus is corpus/<name>/, tools/fuzz runs them.
function(shipsim_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cc)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

shipsim_fuzz_target(n2k shipsim_io)            # NMEA 2000 command decoding and fast-packet reassembly
shipsim_fuzz_target(candump shipsim_io)        # the candump -l log parser and the replay loader
shipsim_fuzz_target(config shipsim_config)     # ship and scenario YAML files through LoadShipFile/CheckFile
shipsim_fuzz_target(hydro_db shipsim_config PkgConfig::NETCDF)  # the hydrodynamic database (NetCDF) loader
shipsim_fuzz_target(dds_command shipsim_bridge)  # the DDS instructor command validation
# the config target resolves a scenario's ../ships/*.yaml against the repository's config/ (config_fuzz.cc)
target_link_libraries(fuzz_config PRIVATE shipsim_source_dir)
