# shipsim::config: the strict YAML loader (ship and scenario files).
shipsim_test(config_test
  ${CMAKE_CURRENT_LIST_DIR}/ship_file_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/scenario_file_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/scenario_loop_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/scenario_can_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/scenario_dds_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/scenario_waves_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/shipped_files_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/autopilot_file_test.cc
  LIBS shipsim_config
  LABELS config
)
# the hydrodynamic database file (NetCDF-4) and the VERES importer's conventions
shipsim_test(config_hydro_db_test
  ${CMAKE_CURRENT_LIST_DIR}/hydro_db_test.cc
  LIBS shipsim_config PkgConfig::NETCDF
  LABELS config
)
add_test(NAME config_hydro_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/config/hydro_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(config_hydro_cli PROPERTIES LABELS "config")
