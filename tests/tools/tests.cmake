add_test(NAME tools_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
add_test(NAME tools_include_rule COMMAND ${PROJECT_SOURCE_DIR}/tools/check_includes.sh)
shipsim_test(tools_run_golden_test tools/run_golden_test.cc LIBS shipsim_tools_lib LABELS slow)
add_test(NAME tools_run_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/run_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
# DDS end to end in its own network namespace (unshare -n; lo only): run, dds-echo, instructor, console, tshark
add_test(NAME tools_dds_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/dds_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_dds_cli PROPERTIES LABELS dds SKIP_RETURN_CODE 77 TIMEOUT 180)
# issue #6: `shipsim panel mesh`, its VTK and PNG output
shipsim_test(tools_panel_mesh_output_test tools/panel_mesh_output_test.cc LIBS shipsim_tools_lib)
add_test(NAME tools_panel_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/panel_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
# trajectories independent of glibc's CPU dispatch (rt_core/det_math.h): every scenario with FMA/AVX2 variants off
add_test(NAME tools_det_math_dispatch COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/det_math_dispatch_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_det_math_dispatch PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
