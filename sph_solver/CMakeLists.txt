# SPH physics library: weakly compressible SPH water jet (no I/O, no coupling).
add_library(sph_physics STATIC
  config.cpp
  eos.cpp
  neighbour_grid.cpp
  near_list.cpp
  fluid_dynamics.cpp
  fluid_pair_terms.cpp
  particle_shifting.cpp
  ballistic_skip.cpp
  surface_mirror.cpp
  grain_forces.cpp
  time_step.cpp
  jet_generator.cpp
  jet_conditions.cpp
  material_lottery.cpp
  material_eos.cpp
  wall_boundary.cpp
  jet_inlet.cpp
  impact_record.cpp
  solver.cpp
)
# sqrt in the pair loop becomes a vector instruction only without errno (fluid_pair_terms.cpp).
set_source_files_properties(fluid_pair_terms.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
target_include_directories(sph_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_physics PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# The coupling adapter plugs in here when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/adapter/CMakeLists.txt)
  add_subdirectory(adapter)
endif()
