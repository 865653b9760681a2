# Regression testing (issue 5): unit tests of compare/regress, and the project's
# own reference suite (tests/reference/manifest.json) run through `camanim regress`.
target_sources(camanim_tests PRIVATE test_block_test.cpp test_regress.cpp)

# The reference suite: every frame must match its committed reference. On failure
# the report shows new | reference | diff; regenerate on purpose with
#   camanim regress tests/reference/manifest.json --update
add_test(NAME regress.reference_suite
         COMMAND $<TARGET_FILE:camanim> regress tests/reference/manifest.json
                 --report ${PROJECT_BINARY_DIR}/regress-report --junit ${PROJECT_BINARY_DIR}/regress.xml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(regress.reference_suite PROPERTIES FIXTURES_SETUP regress_junit TIMEOUT 120)

# The JUnit file it wrote is well-formed XML with consistent counts (Debian's python3).
find_program(CAMANIM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(CAMANIM_PYTHON3)
  add_test(NAME regress.junit_well_formed
           COMMAND ${CAMANIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_junit.py ${PROJECT_BINARY_DIR}/regress.xml --min-tests 10)
  set_tests_properties(regress.junit_well_formed PROPERTIES FIXTURES_REQUIRED regress_junit)
endif()
