add_test(NAME tools_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
add_test(NAME tools_include_rule COMMAND ${PROJECT_SOURCE_DIR}/tools/check_includes.sh)
# the rule rejects planted forbidden includes, and the io/bridge/config/loop binaries load no BLAS or SuiteSparse
add_test(NAME tools_include_rule_rejects COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/include_rule_test.sh
         ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:rt_core_loop_test>)
shipsim_test(tools_run_golden_test tools/run_golden_test.cc LIBS shipsim_tools_lib LABELS slow)
# Second label `threads` (the TSan pass): as for bridge_test (tests/bridge/tests.cmake), once discovered.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/tools_run_golden_test_labels.cmake
     "if(tools_run_golden_test_TESTS)\n  set_tests_properties(\${tools_run_golden_test_TESTS} PROPERTIES LABELS \"slow;threads\")\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/tools_run_golden_test_labels.cmake)
add_test(NAME tools_run_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/run_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_run_cli PROPERTIES LABELS threads)  # the loop thread, the feeder/trace/status thread
# the live panel coupling of `shipsim run` (docs/live_coupling.md): the worker thread beside the loop's
add_test(NAME tools_run_panel COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/run_panel_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_run_panel PROPERTIES LABELS threads)
# the live coupling's waves in WaveField over DDS (a private network namespace)
add_test(NAME tools_run_panel_dds COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/run_panel_dds_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_run_panel_dds PROPERTIES LABELS "dds;netns;threads" SKIP_RETURN_CODE 77 TIMEOUT 180)
# the live panel worker's faults in the whole simulator: its own divergence, and NaN, runaway, throwing and
# stalling answers laid over it (--worker-fault), counted in the JSON and SimStatus (a private network namespace).
# Not `threads`: its threads are tools_run_panel_dds's, which the TSan pass runs
add_test(NAME tools_worker_fault COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/worker_fault_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_worker_fault PROPERTIES LABELS "dds;netns" SKIP_RETURN_CODE 77 TIMEOUT 240)
# DDS end to end in its own network namespace (unshare -n; lo only): run, dds-echo, instructor, console, tshark
add_test(NAME tools_dds_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/dds_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_dds_cli PROPERTIES LABELS dds SKIP_RETURN_CODE 77 TIMEOUT 180)
# a DDS console (dds-echo) SIGKILLed and restarted mid-run: state and ShipInfo again, the loop undisturbed
add_test(NAME tools_dds_restart COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/dds_restart_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_dds_restart PROPERTIES LABELS dds SKIP_RETURN_CODE 77 TIMEOUT 120)
# SIGTERM and SIGKILL mid-run: complete outputs after SIGTERM; after SIGKILL the trace's complete rows parse
add_test(NAME tools_run_kill COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/run_kill_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_run_kill PROPERTIES LABELS threads TIMEOUT 180)
# two own ships in one exercise (issue #16 section 3): `shipsim run` own1 and own2 in two network namespaces joined
# by a veth pair on config/dds/exercise.xml; each console's traffic list, positions across the link, an order for
# own1 ignored (not rejected) by own2
add_test(NAME tools_exercise_netns COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/exercise_netns_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_exercise_netns PROPERTIES LABELS "dds;netns" SKIP_RETURN_CODE 77 TIMEOUT 180)
# two simulators with one ship id on one domain (issue #16 section 3): both warn once and count the other writer
# (telemetry, SimStatus, the console's title); a third with another id beside them counts nothing
add_test(NAME tools_ship_id_clash COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/ship_id_clash_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_ship_id_clash PROPERTIES LABELS dds SKIP_RETURN_CODE 77 TIMEOUT 120)
# the exercise network's interface deleted under a running simulator: the loop runs on and SIGTERM still ends the
# run cleanly (config/dds/exercise.xml's single receive thread; issue #16 section 4)
add_test(NAME tools_dds_link_loss COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/dds_link_loss_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_dds_link_loss PROPERTIES LABELS "dds;netns" SKIP_RETURN_CODE 77 TIMEOUT 120)
# `shipsim panel mesh`, its VTK and PNG output
shipsim_test(tools_panel_mesh_output_test tools/panel_mesh_output_test.cc LIBS shipsim_tools_lib)
shipsim_test(tools_panel_hydro_db_test tools/panel_hydro_db_test.cc LIBS shipsim_tools_lib)
# the source paper's findings from the live coupling turning, CI-size mesh (four 1,500 s turns, a few seconds each)
add_test(NAME tools_panel_live_findings COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/panel_live_findings_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_panel_live_findings PROPERTIES TIMEOUT 300)
# the source paper's drift findings at the live worker's level, CI-size mesh
shipsim_test(tools_panel_live_physics_test tools/panel_live_physics_test.cc LIBS shipsim_tools_lib)
# the panel system cache (tools/session/panel_cache.h)
shipsim_test(tools_panel_cache_test tools/panel_cache_test.cc LIBS shipsim_tools_lib)
shipsim_test(tools_worker_faults_test tools/worker_faults_test.cc LIBS shipsim_tools_lib)
# plots (tools/output/plot): the same panels as SVG and PNG
shipsim_test(tools_plot_output_test tools/plot_output_test.cc LIBS shipsim_tools_lib)
add_test(NAME tools_panel_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/panel_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
# `shipsim panel drift`: a coarse hemisphere at one ka, fixed and free (JSON keys, symmetry, signs), bad input
add_test(NAME tools_panel_drift_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/panel_drift_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_panel_drift_cli PROPERTIES TIMEOUT 300)
# `shipsim panel turn`: a coarse hemisphere in a steady turn and along a maneuver CSV, bad input
add_test(NAME tools_panel_turn_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/panel_turn_cli_test.sh $<TARGET_FILE:shipsim>)
set_tests_properties(tools_panel_turn_cli PROPERTIES TIMEOUT 300)
# trajectories independent of glibc's CPU dispatch (rt_core/det_math.h): every scenario with FMA/AVX2 variants off
add_test(NAME tools_det_math_dispatch COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/det_math_dispatch_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_det_math_dispatch PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# the panel solver's deterministic mode independent of glibc's and OpenBLAS's CPU dispatch (BoundarySystemOptions::
# deterministic): a probe's hashes of the forces under hwcaps switched off and several OPENBLAS_CORETYPE kernels
add_executable(panel_det_probe tools/panel_det_probe.cc)
target_link_libraries(panel_det_probe PRIVATE shipsim_panel)
add_test(NAME tools_panel_det_dispatch COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/panel_det_dispatch_test.sh $<TARGET_FILE:panel_det_probe>)
set_tests_properties(tools_panel_det_dispatch PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# the S-175 turn in head waves beside the calm one (tools/run's job): drift keys, down-wave drift, the comparison
# plot, the run trace's first-order motions
add_test(NAME tools_waves_cli COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/waves_cli_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
# the CAN counters in the telemetry JSON and in SimStatus's CAN summary (docs/can.md "Faults")
shipsim_test(tools_can_status_test tools/can_status_test.cc LIBS shipsim_tools_lib)
# SIGKILL mid-run on a real vcan in the qemu VM (tests/vcan/README.md): the CAN log's and the trace's complete lines
# parse (the candump parser replays the log). Label and lock as the other VM tests (tests/io/tests.cmake).
add_test(NAME vcan_kill COMMAND ${PROJECT_SOURCE_DIR}/tests/vcan/shipsim_kill_vm_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(vcan_kill PROPERTIES LABELS "vcan;slow" TIMEOUT 900 RESOURCE_LOCK vcan_vm COST 1000)
# the reference autopilot (`shipsim autopilot`): schedule, report metrics, frames over a socketpair, and the node
# closing the loop on the S-175 in beam seas with the shipped gains (the host twin of vcan_autopilot)
shipsim_test(tools_autopilot_test tools/autopilot_test.cc LIBS shipsim_tools_lib)
# one scenario file runs the whole simulator: its can:, dds:, initial.waves sections reach `shipsim run`, each flag
# overrides its section (issue #16 §1); DDS in its own network namespace
add_test(NAME tools_run_sections COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/run_sections_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_run_sections PROPERTIES LABELS dds SKIP_RETURN_CODE 77 TIMEOUT 180)
# the soak (issue #16 §6): an hour simulated at 100 Hz, deterministic, CAN replay, DDS and waves, twice: memory,
# lost frames, the same trace hash (about 75 s here)
add_test(NAME tools_soak COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/soak_test.sh $<TARGET_FILE:shipsim> ${PROJECT_SOURCE_DIR})
# COST: the longest tests start first in a fresh build tree (no timing history), not at the end of the run
set_tests_properties(tools_soak PROPERTIES LABELS "slow;dds" SKIP_RETURN_CODE 77 TIMEOUT 600 COST 500)

# the next longest end-to-end tests (30-70 s each under ASan) start early too, after the VM chain and the soak
set_tests_properties(tools_waves_cli tools_panel_drift_cli tools_panel_cli tools_exercise_netns tools_dds_cli
                     tools_run_cli PROPERTIES COST 200)
