# tools — the composition root: the `shipsim` executable wires config, rt_core, io and bridge.
#   commands/  one file per subcommand, each registered by Add<Name>Command (commands/command.h)
#   session/   a run of the loop (RunSession) and its attachments: CAN, DDS, trace, telemetry file, status line
#   output/    file writers: CSV, JSON, plots (SVG and PNG through cairo), mesh PNG renderings, VTK
#   common/    what several commands share: scenario loading, DDS settings, stop signals, the raw terminal
add_library(shipsim_tools_lib STATIC
  commands/check_config_command.cc
  commands/command.cc
  commands/console_command.cc
  commands/dds_echo_command.cc
  commands/helm_command.cc
  commands/hydro_command.cc
  commands/instructor_command.cc
  commands/maneuver_command.cc
  commands/panel_command.cc
  commands/panel_drift_command.cc
  commands/panel_radiation_command.cc
  commands/run_command.cc
  common/dds_common.cc
  common/load_scenario.cc
  common/load_seakeeping.cc
  common/raw_terminal.cc
  common/stop_signal.cc
  output/cairo_util.cc
  output/csv.cc
  output/json_file.cc
  output/plot.cc
  output/png_render.cc
  output/vtk_writer.cc
  commands/panel_mesh_command.cc
  session/can_attachment.cc
  session/command_feeder.cc
  session/dds_attachment.cc
  session/run_session.cc
  session/status_line.cc
  session/telemetry_file.cc
  session/trace_writer.cc
)
target_include_directories(shipsim_tools_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipsim_tools_lib PUBLIC shipsim_config shipsim_rt_core shipsim_analysis shipsim_panel shipsim_io shipsim_bridge
                      fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)
# the fallback for --dds-config's default (common/dds_common.h: DefaultDdsConfigFile); on that file only, so that
# the other objects' compile lines name no absolute path and ccache can share them between clones (tools/build)
set_source_files_properties(common/dds_common.cc PROPERTIES
                            COMPILE_DEFINITIONS "SHIPSIM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# output/: plots (SVG and PNG surfaces) and mesh renderings with Debian's libcairo2-dev; fontconfig, which cairo
# draws text with, to free its caches at exit
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg fontconfig)
target_link_libraries(shipsim_tools_lib PUBLIC PkgConfig::CAIRO)

add_executable(shipsim shipsim.cc)
target_link_libraries(shipsim PRIVATE shipsim_tools_lib CLI11::CLI11)
