# Abrasive waterjet machining co-simulation: two solvers and a coupler.
cmake_minimum_required(VERSION 3.25)
project(awjm LANGUAGES C CXX VERSION 0.1.0)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# All dependencies come from Debian packages (see scripts/install_deps.sh).
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(cppzmq REQUIRED CONFIG)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Protobuf REQUIRED)
find_package(GTest REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# The Python participants (participants/) run on Debian's python3, whose
# python3-zmq and python3-protobuf scripts/setup.sh installs.
set(AWJ_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with python3-zmq and python3-protobuf, for participants/")

enable_testing()

# AWJ_SKIP leaves parts out of a developer build (e.g. "output;fem_solver").
set(AWJ_SKIP "" CACHE STRING "Parts to leave out of the build")
foreach(component protocol sph_solver fem_solver coupler tests)
  if(NOT component IN_LIST AWJ_SKIP)
    add_subdirectory(${component})
  endif()
endforeach()
