# Everything the three processes share: the wire messages and the case schema
# (Protobuf, generated code stays here), the case reader, the ZeroMQ transport
# and the output formats.
# protoc runs from the project root so that generated code is included as
# "protocol/x.pb.h", the same name the .proto imports use.
set(generated)
foreach(name case coupling)
  list(APPEND generated ${PROJECT_BINARY_DIR}/protocol/${name}.pb.cc ${PROJECT_BINARY_DIR}/protocol/${name}.pb.h)
endforeach()
add_custom_command(
  OUTPUT ${generated}
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR} --cpp_out ${PROJECT_BINARY_DIR}
          protocol/case.proto protocol/coupling.proto
  DEPENDS case.proto coupling.proto
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Generating the protocol's C++ code")
add_library(protocol_messages STATIC ${generated})
target_include_directories(protocol_messages PUBLIC ${PROJECT_BINARY_DIR})
target_link_libraries(protocol_messages PUBLIC protobuf::libprotobuf)

# The same messages for Python (participants/*.py): protocol/case_pb2.py and
# protocol/coupling_pb2.py under protocol/python/ of the build tree, the
# folder those participants put on their import path.
set(python_out ${CMAKE_CURRENT_BINARY_DIR}/python)
set(generated_python ${python_out}/protocol/case_pb2.py ${python_out}/protocol/coupling_pb2.py)
add_custom_command(
  OUTPUT ${generated_python}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${python_out}
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR} --python_out ${python_out}
          protocol/case.proto protocol/coupling.proto
  DEPENDS case.proto coupling.proto
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Generating the protocol's Python code")
add_custom_target(protocol_python ALL DEPENDS ${generated_python})

add_library(protocol_case STATIC case_file.cpp case_checks.cpp case_checker.cpp case_checks_coupling.cpp case_checks_sph.cpp
  case_checks_fem.cpp case_checks_gmsh.cpp case_checks_estimate.cpp case_estimate.cpp machine_memory.cpp case_error.cpp case_values.cpp endpoint.cpp input_file.cpp command_line.cpp)
target_include_directories(protocol_case PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(protocol_case PUBLIC protocol_messages)

add_library(protocol_transport STATIC channel.cpp coupler_channel.cpp participant_channel.cpp participant_loop.cpp solver_main.cpp solver_participant.cpp)
target_include_directories(protocol_transport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(protocol_transport PUBLIC protocol_messages protocol_case protocol_output cppzmq)

foreach(part output)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST AWJ_SKIP)
    add_subdirectory(${part})
  endif()
endforeach()
