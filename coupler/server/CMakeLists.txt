# The coupler program: a thin ZeroMQ server over the contact and window libraries.
add_library(coupler_server STATIC coupling_server.cpp coupling_window.cpp coupling_report.cpp coupling_checkpoint.cpp coupling_support.cpp
            interface_from_wire.cpp)
target_include_directories(coupler_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coupler_server PUBLIC coupler_contact coupler_coupling protocol_transport protocol_output protocol_case)

add_executable(coupler main.cpp)
target_link_libraries(coupler PRIVATE coupler_server)
set_target_properties(coupler PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
