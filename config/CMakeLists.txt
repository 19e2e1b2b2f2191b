# shipsim::config — YAML ship and scenario files -> validated parameter structs (the only yaml-cpp user).
add_library(shipsim_config
  loader.cc
)
add_library(shipsim::config ALIAS shipsim_config)
target_include_directories(shipsim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipsim_config PUBLIC shipsim_rt_core PRIVATE yaml-cpp fmt::fmt)
target_sources(shipsim_config PRIVATE hull_offsets.cc)  # ShipX .mgf hull offsets (issue #6)
