# The coupler: contact (pure computation), window logic, and its ZeroMQ server.
foreach(part contact coupling server)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST AWJ_SKIP)
    add_subdirectory(${part})
  endif()
endforeach()
