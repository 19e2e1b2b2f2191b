# tools — the composition root: the `shipsim` executable wires config, rt_core, io and bridge.
#   commands/  one file per subcommand, each registered by Add<Name>Command (commands/command.h)
#   session/   a run of the loop (RunSession) and its attachments: CAN, DDS, trace, telemetry file, status line
#   output/    file writers: CSV, JSON, plots (SVG and PNG through cairo), mesh PNG renderings, VTK
#   common/    what several commands share: scenario loading, DDS settings, stop signals, the raw terminal
#   station/   `shipsim station`'s HTTP and WebSocket server and the page it serves (web/, built into the binary)
add_library(shipsim_tools_lib STATIC
  commands/autopilot_command.cc
  commands/check_config_command.cc
  commands/command.cc
  commands/console_command.cc
  commands/dds_echo_command.cc
  commands/helm_command.cc
  commands/hydro_command.cc
  commands/instructor_command.cc
  commands/maneuver_command.cc
  commands/maneuver_live.cc
  commands/panel_command.cc
  commands/panel_drift_command.cc
  commands/panel_drift_options.cc
  commands/panel_drift_setup.cc
  commands/panel_wave_pattern.cc
  commands/panel_hydro_db_command.cc
  commands/panel_turn_command.cc
  commands/panel_radiation_command.cc
  commands/panel_spectrum_command.cc
  commands/run_command.cc
  commands/station_command.cc
  common/autopilot.cc
  common/dds_common.cc
  common/instructor_args.cc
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
  session/panel_cache.cc
  session/panel_worker.cc
  session/run_session.cc
  session/status_line.cc
  session/telemetry_file.cc
  session/worker_faults.cc
  session/trace_writer.cc
)
target_include_directories(shipsim_tools_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipsim_tools_lib PUBLIC shipsim_config shipsim_rt_core shipsim_analysis shipsim_panel shipsim_io shipsim_bridge
                      fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)
# The panel system cache's key includes the version of the code that assembles and factorises the system
# (session/panel_cache.h): a SHA-256 of its sources, taken now and again whenever one of them changes (CMake
# re-configures then), so that a kept operator is never used with code that would compute another.
set(SHIPSIM_PANEL_ASSEMBLY_SOURCES
    rt_core/panel/bvp.cc rt_core/panel/bvp.h rt_core/panel/influence.cc rt_core/panel/influence.h
    rt_core/panel/det_linalg.cc rt_core/panel/det_linalg.h rt_core/det_math.cc rt_core/det_math.h
    rt_core/panel/mesh_types.cc)
set(_assembly_text "")
foreach(f IN LISTS SHIPSIM_PANEL_ASSEMBLY_SOURCES)
  file(SHA256 "${PROJECT_SOURCE_DIR}/${f}" _h)
  string(APPEND _assembly_text "${_h}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${f}")
endforeach()
string(SHA256 SHIPSIM_PANEL_ASSEMBLY_SHA256 "${_assembly_text}")
set_source_files_properties(session/panel_cache.cc PROPERTIES
                            COMPILE_DEFINITIONS "SHIPSIM_PANEL_ASSEMBLY_SHA256=\"${SHIPSIM_PANEL_ASSEMBLY_SHA256}\"")
# the fallback for --dds-config's default (common/dds_common.h: DefaultDdsConfigFile); on that file only, so that
# the other objects' compile lines name no absolute path and ccache can share them between clones (tools/build)
set_source_files_properties(common/dds_common.cc PROPERTIES
                            COMPILE_DEFINITIONS "SHIPSIM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# output/: plots (SVG and PNG surfaces) and mesh renderings with Debian's libcairo2-dev; fontconfig, which cairo
# draws text with, to free its caches at exit
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg fontconfig)
target_link_libraries(shipsim_tools_lib PUBLIC PkgConfig::CAIRO)

# station/: the HTTP and WebSocket server on Boost.Beast (header-only, Debian's libboost-dev 1.74; docs/station.md
# says why), in a library of its own so that only web_server.cc sees Boost's headers (~25 s to compile), and the
# page's files from station/web/ built in as byte arrays by a CMake step (nothing is read from disk at run time)
find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS headers)
find_package(Threads REQUIRED)
set(station_web_files index.html station.css station.js)
list(TRANSFORM station_web_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/station/web/ OUTPUT_VARIABLE station_web_paths)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/station_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/station_assets.cc
          -DBASE=${CMAKE_CURRENT_SOURCE_DIR}/station/web "-DFILES=${station_web_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/station/embed_assets.cmake
  DEPENDS ${station_web_paths} ${CMAKE_CURRENT_SOURCE_DIR}/station/embed_assets.cmake
  COMMENT "Embedding the station page (tools/station/web)"
  VERBATIM)
add_library(shipsim_station STATIC station/web_server.cc ${CMAKE_CURRENT_BINARY_DIR}/station_assets.cc)
target_include_directories(shipsim_station PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipsim_station PRIVATE Boost::headers Threads::Threads fmt::fmt)
if(SHIPSIM_TSAN)
  # GCC 12 warns (-Wtsan, an error under -Werror) that ThreadSanitizer does not model the stand-alone fences inside
  # Boost.Asio; the station's server runs on one thread and no `threads` test runs it
  target_compile_options(shipsim_station PRIVATE -Wno-tsan)
endif()
target_link_libraries(shipsim_tools_lib PUBLIC shipsim_station)

add_executable(shipsim shipsim.cc)
target_link_libraries(shipsim PRIVATE shipsim_tools_lib CLI11::CLI11)
