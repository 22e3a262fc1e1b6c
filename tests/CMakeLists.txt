# Each component's tests live in a folder of their own; system tests run the
# three programs together.
include(GoogleTest)
foreach(dir protocol output sph fem coupler system)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST AWJ_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
