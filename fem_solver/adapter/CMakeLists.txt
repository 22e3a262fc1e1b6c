# fem_solver's coupling adapter (protocol v1, surface role) and its program.
add_library(fem_adapter STATIC config_from_case.cpp fem_participant.cpp)
target_include_directories(fem_adapter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fem_adapter PUBLIC fem_physics protocol_transport protocol_case protocol_output)

add_executable(fem_solver main.cpp)
target_link_libraries(fem_solver PRIVATE fem_adapter)
set_target_properties(fem_solver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
