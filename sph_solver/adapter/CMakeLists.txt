# sph_solver's coupling adapter (protocol v1, particles role) and its program.
add_library(sph_adapter STATIC config_from_case.cpp sph_participant.cpp)
target_include_directories(sph_adapter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_adapter PUBLIC sph_physics protocol_transport protocol_case protocol_output)

add_executable(sph_solver main.cpp)
target_link_libraries(sph_solver PRIVATE sph_adapter)
set_target_properties(sph_solver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
