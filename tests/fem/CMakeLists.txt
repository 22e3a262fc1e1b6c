add_executable(fem_tests
  hex8_test.cpp
  hourglass_test.cpp
  mesh_and_surface_test.cpp
  patch_test.cpp
  conservation_test.cpp
  bar_impact_test.cpp
  config_validation_test.cpp
  plastic_kinematic_test.cpp
)
target_link_libraries(fem_tests PRIVATE fem_physics GTest::gtest_main)
gtest_discover_tests(fem_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fem TIMEOUT 60)
