# `glassay bench` end to end on a tiny filter: it runs, prints its tables and writes bench.json.
# Speed is never asserted: the benchmark reports, it does not judge.
add_executable(glassay_bench_integration_tests test_bench.cpp)
target_link_libraries(glassay_bench_integration_tests PRIVATE
  glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_bench_integration_tests TEST_PREFIX "integration.bench."
  PROPERTIES LABELS glassay_runs TIMEOUT 120)
