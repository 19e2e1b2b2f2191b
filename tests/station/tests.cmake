# `shipsim station` (docs/station.md): the pure parts as unit tests; the page in headless Chromium against a live
# simulator in its own network namespace (root or unprivileged user namespaces; exit 77 = skipped otherwise). The
# browser test keeps its screenshot in build/test-artefacts/station_turn.png. About 70-140 s here, 140-260 s under ASan on a
# loaded VM (the simulator then runs slower than 4x and the turn takes longer): hence the timeout.
shipsim_test(station_unit_test station/station_unit_test.cc LIBS shipsim_tools_lib LABELS unit)
add_test(NAME station_browser
         COMMAND ${PROJECT_SOURCE_DIR}/tests/station/station_browser_test.sh $<TARGET_FILE:shipsim>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-artefacts)
set_tests_properties(station_browser PROPERTIES LABELS "browser;dds" SKIP_RETURN_CODE 77 TIMEOUT 480 COST 400)
