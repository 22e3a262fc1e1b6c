add_executable(fem_tests
  hex8_test.cpp
  hex8_lanes_test.cpp
  mesh_quality_test.cpp
  hourglass_test.cpp
  mesh_and_surface_test.cpp
  patch_test.cpp
  conservation_test.cpp
  bar_impact_test.cpp
  config_validation_test.cpp
  plastic_kinematic_test.cpp
  johnson_cook_test.cpp
  gmsh_reader_test.cpp
  cylinder_mesher_test.cpp
  nonreflecting_boundary_test.cpp
  erosion_test.cpp
  energy_balance_test.cpp
  velocity_region_test.cpp
  penetration_test.cpp
  selective_reduced_hex_test.cpp
  mixed_time_integration_test.cpp
)
target_link_libraries(fem_tests PRIVATE fem_physics GTest::gtest_main)
gtest_discover_tests(fem_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fem TIMEOUT 60)

# Cases read through the adapter (config_from_case), fem_solver's library
# alone: the Taylor bar, a mesh made by the real gmsh program, fem.johnson_cook.
add_executable(fem_case_tests taylor_bar_test.cpp gmsh_program_test.cpp johnson_cook_case_test.cpp
               full_integration_case_test.cpp gmsh_content_test.cpp mixed_time_integration_case_test.cpp)
target_link_libraries(fem_case_tests PRIVATE fem_adapter GTest::gtest_main)
target_compile_definitions(fem_case_tests PRIVATE
  AWJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AWJ_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
# Idle OpenMP threads sleep (as in run_coupled.sh): ctest -j shares the cores,
# and spinning threads then slow the Taylor bar (2366 nodes) tenfold.
gtest_discover_tests(fem_case_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fem TIMEOUT 60
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Checkpoint and restart: the physics library's state through the HDF5
# checkpoint (Solver::visit_state), and the adapter's whole restart. One
# thread: bit identity needs the reductions' order fixed.
add_executable(fem_checkpoint_tests checkpoint_restart_test.cpp fem_participant_restart_test.cpp)
target_link_libraries(fem_checkpoint_tests PRIVATE fem_adapter GTest::gtest_main)
target_compile_definitions(fem_checkpoint_tests PRIVATE AWJ_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
gtest_discover_tests(fem_checkpoint_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fem TIMEOUT 120
                     ENVIRONMENT OMP_NUM_THREADS=1)
