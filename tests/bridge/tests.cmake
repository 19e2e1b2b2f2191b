# DDS bridge. Every test case runs as its own process in its own network namespace (netns_main.cc,
# root needed), so this suite links gtest without gtest_main and registers itself.
add_executable(bridge_test bridge/bridge_test.cc bridge/wave_field_test.cc bridge/netns_main.cc)
target_link_libraries(bridge_test PRIVATE shipsim_bridge shipsim_rt_core shipsim_source_dir GTest::gtest)
gtest_discover_tests(bridge_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "dds" TIMEOUT 60)
# Second label `threads` (the TSan pass: ctest -L threads): gtest_discover_tests (CMake 3.25) flattens a list given
# in PROPERTIES ("dds;threads" became LABELS dds + a bogus property), so it is set once the tests are discovered.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bridge_test_labels.cmake
     "if(bridge_test_TESTS)\n  set_tests_properties(\${bridge_test_TESTS} PROPERTIES LABELS \"dds;threads\")\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/bridge_test_labels.cmake)
