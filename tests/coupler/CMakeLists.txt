# Unit tests of the coupler: its contact library and its wire boundary.
add_executable(coupler_tests
  test_bilinear_quad.cpp
  test_penalty_contact.cpp
  test_penalty_spring.cpp
  test_face_hash.cpp
  test_surface_support.cpp
  test_reaction_patch.cpp
  test_stiffness_mass.cpp
  test_nearest_face.cpp)
target_link_libraries(coupler_tests PRIVATE coupler_contact GTest::gtest_main)
gtest_discover_tests(coupler_tests)

add_executable(coupler_server_tests interface_from_wire_test.cpp)
target_link_libraries(coupler_server_tests PRIVATE coupler_server GTest::gtest_main)
gtest_discover_tests(coupler_server_tests)

add_executable(coupler_coupling_tests energy_balance_test.cpp run_guards_test.cpp)
target_link_libraries(coupler_coupling_tests PRIVATE coupler_coupling GTest::gtest_main)
gtest_discover_tests(coupler_coupling_tests)
