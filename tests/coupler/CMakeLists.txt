# Unit tests of the coupler's contact library.
add_executable(coupler_tests
  test_bilinear_quad.cpp
  test_penalty_contact.cpp
  test_face_hash.cpp)
target_link_libraries(coupler_tests PRIVATE coupler_contact GTest::gtest_main)
gtest_discover_tests(coupler_tests)
