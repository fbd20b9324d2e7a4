# index.html in real headless Chromium (Debian's chromium package): the page script must finish
# without errors and markup injected through driver strings must never run.

# For other tests (integration) that check a real run's report: bash ${GLASSAY_CHECK_REPORT_SCRIPT} DIR
set(GLASSAY_CHECK_REPORT_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/check_report.sh
    CACHE INTERNAL "Checks REPORT_DIR/index.html in headless Chromium")

add_executable(make_sample_report make_sample_report.cpp)
target_link_libraries(make_sample_report PRIVATE glassay_reports)

set(sample_report ${CMAKE_CURRENT_BINARY_DIR}/sample-report)
add_test(NAME browser.make_sample_report COMMAND make_sample_report ${sample_report})
set_tests_properties(browser.make_sample_report PROPERTIES FIXTURES_SETUP browser_sample_report)

add_test(NAME browser.sample_report_renders
         COMMAND bash ${GLASSAY_CHECK_REPORT_SCRIPT} ${sample_report})
set_tests_properties(browser.sample_report_renders PROPERTIES
  FIXTURES_REQUIRED browser_sample_report TIMEOUT 180)

# The compare page make_sample_report writes beside it (before/after images, markup everywhere).
add_test(NAME browser.sample_compare_renders
         COMMAND bash ${GLASSAY_CHECK_REPORT_SCRIPT} ${sample_report}/compare)
set_tests_properties(browser.sample_compare_renders PROPERTIES
  FIXTURES_REQUIRED browser_sample_report TIMEOUT 180)

# The matrix page of both sample runs (markup in run names, messages, ids and renderers).
add_test(NAME browser.sample_matrix_renders
         COMMAND bash ${GLASSAY_CHECK_REPORT_SCRIPT} ${sample_report}/matrix)
set_tests_properties(browser.sample_matrix_renders PROPERTIES
  FIXTURES_REQUIRED browser_sample_report TIMEOUT 180)

# The checker itself must reject broken pages, or the test above would prove nothing.
foreach(broken IN ITEMS "pwned|injected markup ran" "live-markup|became live elements"
                        "script-error|script errors" "unfinished|did not finish")
  string(REPLACE "|" ";" broken "${broken}")
  list(GET broken 0 fixture)
  list(GET broken 1 reason)
  add_test(NAME browser.checker_rejects_${fixture}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expect_check_failure.sh
                   ${GLASSAY_CHECK_REPORT_SCRIPT} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/${fixture}
                   "${reason}")
  set_tests_properties(browser.checker_rejects_${fixture} PROPERTIES TIMEOUT 180)
endforeach()

# Without a browser the checker must fail loudly, never pass.
# expect_run checks both: a non-zero exit and the message.
add_test(NAME browser.checker_requires_chromium
         COMMAND ${GLASSAY_EXPECT_RUN} nonzero "ERROR: Chromium not found" --
                 ${CMAKE_COMMAND} -E env CHROMIUM=${CMAKE_CURRENT_BINARY_DIR}/no-such-chromium
                 bash ${GLASSAY_CHECK_REPORT_SCRIPT} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/unfinished)
