# NMEA 2000 codec (io/n2k) and geodesy (rt_core/geodesy, used by io for 129025).
shipsim_test(io_n2k_test io/n2k_test.cc LIBS shipsim_io)
shipsim_test(io_can_node_test io/can_node_test.cc LIBS shipsim_io shipsim_config LABELS threads)
shipsim_test(io_geodesy_test io/geodesy_test.cc LIBS shipsim_rt_core)

# the canboat cross-check: n2k_emit writes frames + intended values, canboatjs' analyzerjs decodes them
add_executable(n2k_emit io/n2k_emit.cc)
target_link_libraries(n2k_emit PRIVATE shipsim_io)
add_test(NAME canboat_decode
         COMMAND ${PROJECT_SOURCE_DIR}/tests/canboat/canboat_check.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:n2k_emit>)
set_tests_properties(canboat_decode PROPERTIES LABELS "canboat" TIMEOUT 600 SKIP_RETURN_CODE 77)

# Real SocketCAN in a qemu VM booting Debian's kernel (tests/vcan/README.md): `ctest -R vcan`. They build the VM
# image once into ${PROJECT_BINARY_DIR}/vcan-vm (a lock serialises that).
add_test(NAME vcan_smoke COMMAND ${PROJECT_SOURCE_DIR}/tests/vcan/vcan_smoke_test.sh ${PROJECT_BINARY_DIR})
add_test(NAME vcan_shipsim_in_vm COMMAND ${PROJECT_SOURCE_DIR}/tests/vcan/shipsim_in_vm_test.sh ${PROJECT_BINARY_DIR})
add_test(NAME vcan_can_hil
         COMMAND ${PROJECT_SOURCE_DIR}/tests/vcan/shipsim_can_vm_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME vcan_can_recovery
         COMMAND ${PROJECT_SOURCE_DIR}/tests/vcan/shipsim_can_recovery_vm_test.sh ${PROJECT_BINARY_DIR})
# spoofed source, malformed frames, bus-off error frames and a cangen flood under a running shipsim, one boot
add_test(NAME vcan_can_faults
         COMMAND ${PROJECT_SOURCE_DIR}/tests/vcan/shipsim_can_faults_vm_test.sh ${PROJECT_BINARY_DIR})
# the reference autopilot (`shipsim autopilot`) holding course and changing it 30 deg against shipsim on vcan0 in beam
# seas, two processes in the VM; its report bounded, the recorded log replayed twice on the host, bit for bit
add_test(NAME vcan_autopilot
         COMMAND ${PROJECT_SOURCE_DIR}/tests/vcan/shipsim_autopilot_vm_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(vcan_smoke vcan_shipsim_in_vm vcan_can_hil vcan_can_recovery vcan_can_faults vcan_autopilot
                     PROPERTIES LABELS "vcan;slow" TIMEOUT 900 RESOURCE_LOCK vcan_vm)
# One VM at a time (the lock), but beside the other tests: the HIL runs are real time inside an emulated CPU, and
# their checks hold with the host's other core busy (all four passed with a busy loop on it, 2026-12-24: 204 s; the
# autopilot's bounds are for a loaded host by design). RUN_SERIAL kept the other core idle for ~200 s of CI.
# COST: the VM chain (~5 min in all) starts first, so that it overlaps the rest instead of ending the run.
set_tests_properties(vcan_smoke vcan_shipsim_in_vm vcan_can_hil vcan_can_recovery vcan_can_faults vcan_autopilot
                     PROPERTIES COST 1000)
# CAN faults at the node and loop level (docs/can.md "Faults"): a spoofed source, a babbling node, malformed frames,
# bus-off; its own binary for the counting operator new (tests/rt_core/counting_allocator.h)
shipsim_test(io_can_faults_test io/can_faults_test.cc LIBS shipsim_io)
