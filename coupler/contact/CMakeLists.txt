# Contact library of the coupler: nodes-to-surface penalty contact between SPH
# particles (slave nodes) and the target's exterior quads (master segments).
# Pure computation: no sockets, no I/O.
add_library(coupler_contact STATIC
  bilinear_quad.cpp
  face_hash.cpp
  interface_data.cpp
  nearest_face.cpp
  penalty_contact.cpp
  reaction_patch.cpp
  surface_support.cpp)
target_include_directories(coupler_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coupler_contact PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
