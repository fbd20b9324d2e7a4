# Unit tests of the report writers: schema, escaping, atomic writes, JUnit, HTML and images; and
# of compare and the matrix.
add_executable(glassay_reports_tests
  test_apis.cpp
  test_atomic_file.cpp
  test_base64.cpp
  test_compare.cpp
  test_compare_html.cpp
  test_compare_rules.cpp
  test_deqp_csv.cpp
  test_escape.cpp
  test_figures.cpp
  test_first_look.cpp
  test_html.cpp
  test_html_gate.cpp
  test_images.cpp
  test_junit.cpp
  test_matrix.cpp
  test_results_file.cpp
  test_results_json.cpp
  test_rule_reports.cpp
)
# The EXR test reads files back with OpenEXR itself; the JUnit test parses XML with the pugixml
# that OpenImageIO installs (header-only).
target_link_libraries(glassay_reports_tests PRIVATE
  glassay_reports GTest::gtest_main PkgConfig::OIIO PkgConfig::OPENEXR fmt::fmt)
gtest_discover_tests(glassay_reports_tests TEST_PREFIX "reports." DISCOVERY_TIMEOUT 30)
