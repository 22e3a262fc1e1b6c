# System tests: the three programs together, launched by run_coupled.sh on the
# verification cases in cases/.
add_executable(system_tests
  bad_input_test.cpp jet_on_plate_test.cpp momentum_test.cpp water_hammer_test.cpp
  bar_on_wall_test.cpp lost_participant_test.cpp handshake_test.cpp sph_validation_test.cpp awjm_study_test.cpp
  stability_test.cpp extreme_values_test.cpp erosion_convergence_test.cpp
  python_rigid_plate_test.cpp python_sphere_stream_test.cpp python_command_line_test.cpp python_participant.cpp
  multi_host_test.cpp link_cut_test.cpp three_host_run.cpp host_process.cpp isolated_hosts.cpp study_scripts_test.cpp
  restart_test.cpp same_results.cpp run_support.cpp)
target_link_libraries(system_tests PRIVATE protocol_case protocol_transport HDF5::HDF5 GTest::gtest_main)
target_compile_definitions(system_tests PRIVATE
  AWJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AWJ_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
  AWJ_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out"
  AWJ_PYTHON="${AWJ_PYTHON}" AWJ_PROTOCOL_PYTHON="${PROJECT_BINARY_DIR}/protocol/python")
add_dependencies(system_tests coupler sph_solver fem_solver protocol_python)
gtest_discover_tests(system_tests PROPERTIES TIMEOUT 600)
