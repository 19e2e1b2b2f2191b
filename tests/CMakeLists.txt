# GoogleTest suite; the tree mirrors the sources (tests/rt_core/..., tests/config/...).
find_package(GTest REQUIRED)
include(GoogleTest)

# shipsim_test(NAME SOURCES... [LIBS libs...] [LABELS labels...])
function(shipsim_test name)
  cmake_parse_arguments(T "" "COST" "LIBS;LABELS" ${ARGN})  # COST: ctest's order in a fresh tree, largest first
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} shipsim_source_dir GTest::gtest GTest::gtest_main GTest::gmock)
  # One OpenBLAS thread per test: ctest runs as many tests as there are CPUs, and a panel test's threaded kernels
  # beside them would oversubscribe the machine and starve the real-time VM tests (a watchdog trip under load).
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}" COST ${T_COST} ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endfunction()

include(rt_core/tests.cmake)
include(config/tests.cmake)
include(tools/tests.cmake)
include(io/tests.cmake)
include(bridge/tests.cmake)
include(dds_security/tests.cmake)
include(station/tests.cmake)
