# Unit tests of the shared output library (protocol/output).
add_executable(output_tests
  snapshot_series_test.cpp
  history_table_test.cpp
  run_summary_test.cpp
  crash_safety_test.cpp
  checkpoint_archive_test.cpp)
target_link_libraries(output_tests PRIVATE protocol_output GTest::gtest_main)
gtest_discover_tests(output_tests)
