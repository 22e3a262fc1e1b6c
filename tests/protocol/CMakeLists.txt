add_executable(protocol_tests case_file_test.cpp fem_mesh_case_test.cpp sph_case_test.cpp velocity_region_case_test.cpp
  penetration_case_test.cpp physical_limits_case_test.cpp case_estimate_test.cpp case_fuzz_test.cpp
  window_policy_test.cpp johnson_cook_case_test.cpp command_line_test.cpp)
target_link_libraries(protocol_tests PRIVATE protocol_case coupler_coupling GTest::gtest_main)
# The cases in cases/ are read from the source tree.
target_compile_definitions(protocol_tests PRIVATE AWJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(protocol_tests)
