# tools — the composition root: the `shipsim` executable wires config, rt_core, io and bridge.
add_library(shipsim_tools_lib STATIC
  console_command.cc
  dds_tools.cc
  helm_command.cc
  load_scenario.cc
  maneuver_command.cc
  panel_mesh_command.cc
  panel_radiation_command.cc
  png_render.cc
  run_command.cc
  svg_plot.cc
  vtk_writer.cc
)
target_include_directories(shipsim_tools_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipsim_tools_lib PUBLIC shipsim_config shipsim_rt_core shipsim_analysis shipsim_panel shipsim_io shipsim_bridge
                      fmt::fmt nlohmann_json::nlohmann_json)
# the fallback for --dds-config's default (tools/dds_tools.h: DefaultDdsConfigFile)
target_compile_definitions(shipsim_tools_lib PRIVATE SHIPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# png_render: PNG renderings of panel meshes (Debian's libcairo2-dev; fontconfig, which cairo draws text with, to
# free its caches at exit)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo fontconfig)
target_link_libraries(shipsim_tools_lib PUBLIC PkgConfig::CAIRO)

add_executable(shipsim shipsim.cc)
target_link_libraries(shipsim PRIVATE shipsim_tools_lib CLI11::CLI11)
