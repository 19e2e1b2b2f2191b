# shipsim::config — YAML ship and scenario files -> validated parameter structs (the only yaml-cpp user).
add_library(shipsim_config
  units.cc          # quantities, units and "<number> <unit>" parsing
  yaml_section.cc   # the strict YAML reader: Reporter, Entry, Section, typed values, FILE:LINE: KEY errors
  ship_file.cc      # ship files: LoadShipFile, LoadHullGeometry
  scenario_file.cc  # scenario files: LoadScenarioFile, CheckFile
  can_section.cc    # a scenario's can: section
  dds_section.cc    # a scenario's dds: section
  autopilot_file.cc # the reference autopilot's gains file
  hull_offsets.cc   # ShipX .mgf hull offsets
  hydro_db_file.cc  # the hydrodynamic database: NetCDF-4 in Capytaine's layout, the VERES importer
  netcdf_classic_header.cc  # a classic NetCDF header checked before libnetcdf opens it
)
add_library(shipsim::config ALIAS shipsim_config)
target_include_directories(shipsim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipsim_config PUBLIC shipsim_rt_core PRIVATE yaml-cpp fmt::fmt)
# the hydrodynamic database file (hydro_db_file.cc) is NetCDF-4: Debian's libnetcdf-dev (the only netcdf user)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET GLOBAL netcdf)
target_link_libraries(shipsim_config PRIVATE PkgConfig::NETCDF)
