# Unit tests of the SPH physics library.
add_executable(sph_tests
  eos_test.cpp
  kernel_test.cpp
  neighbour_grid_test.cpp
  near_list_test.cpp
  fluid_pair_terms_test.cpp
  jet_generator_test.cpp
  jet_conditions_test.cpp
  material_lottery_test.cpp
  conservation_test.cpp
  static_fluid_test.cpp
  numerics_test.cpp
  jet_inlet_test.cpp
  variable_h_test.cpp
  wall_boundary_test.cpp
  material_eos_test.cpp
  energy_test.cpp
  surface_mirror_test.cpp
  impact_record_test.cpp
  riemann_test.cpp
  grain_forces_test.cpp
  particle_shifting_test.cpp
  ballistic_skip_test.cpp
)
target_link_libraries(sph_tests PRIVATE sph_physics GTest::gtest_main)

# Case section -> Config through the adapter (cutting conditions).
add_executable(sph_case_tests config_from_case_test.cpp)
target_link_libraries(sph_case_tests PRIVATE sph_adapter GTest::gtest_main)
gtest_discover_tests(sph_case_tests)
gtest_discover_tests(sph_tests)

# Checkpoint and restart of the solver (sph_solver/solver_state.hpp) and of
# its adapter, through the archive of protocol/output.
add_executable(sph_checkpoint_tests solver_checkpoint_test.cpp sph_participant_checkpoint_test.cpp)
target_link_libraries(sph_checkpoint_tests PRIVATE sph_adapter GTest::gtest_main)
gtest_discover_tests(sph_checkpoint_tests)
