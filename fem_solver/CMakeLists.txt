# Explicit-dynamics FEM physics library: hexahedral elements, hypoelastic
# material, central-difference time integration. No I/O, no coupling.
add_library(fem_physics STATIC
  box_mesher.cpp
  cylinder_mesher.cpp
  gmsh_reader.cpp
  mesh_quality.cpp
  hex8.cpp
  hourglass.cpp
  elastic_material.cpp
  element_loop.cpp
  selective_reduced_hex.cpp
  plastic_kinematic.cpp
  johnson_cook.cpp
  boundary.cpp
  erosion.cpp
  surface.cpp
  penetration.cpp
  solver.cpp
  solver_accounts.cpp
  solver_dashpots.cpp
  solver_erosion.cpp
  solver_time_levels.cpp
  time_levels.cpp
)
target_include_directories(fem_physics PUBLIC ${PROJECT_SOURCE_DIR})
# The SIMD element loop keeps the scalar formulas' arithmetic exactly (no
# fused multiply-add), so its results are those of hex8, hourglass and the
# materials bit for bit (tests/fem/plastic_kinematic_test.cpp's golden
# stresses); -fno-math-errno only lets sqrt run in the SIMD lanes.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(element_loop.cpp selective_reduced_hex.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
endif()
target_link_libraries(fem_physics PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
set_target_properties(fem_physics PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/adapter/CMakeLists.txt)
  add_subdirectory(adapter)
endif()
