# DDS Security end to end (docs/dds_security.md): its own network namespace, so root (exit 77 = skipped otherwise).
add_test(NAME dds_security
         COMMAND ${PROJECT_SOURCE_DIR}/tests/dds_security/dds_security_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(dds_security PROPERTIES LABELS dds SKIP_RETURN_CODE 77 TIMEOUT 120 COST 200)
