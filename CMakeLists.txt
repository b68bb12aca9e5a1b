cmake_minimum_required(VERSION 3.20)
project(vmsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VMSIM_WERROR "Treat compiler warnings as errors" ON)
option(VMSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
# The Python module (python/, pybind11): built into build/python/ when pybind11 and the
# interpreter's headers are found; off, or without them, the rest builds as before.
option(VMSIM_PYTHON "Build the Python module (pybind11) into build/python/" ON)
set(VMSIM_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
if(VMSIM_PYTHON)
  set(PYBIND11_FINDPYTHON ON)
  set(Python_EXECUTABLE ${VMSIM_PYTHON_EXECUTABLE})
  find_package(pybind11 2.6 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(STATUS "vmsim: pybind11 not found, the Python module is not built (scripts/install-deps.sh)")
    set(VMSIM_PYTHON OFF)
  else()
    # The static libraries are linked into the module, a shared object.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)

# Warnings for every target of this project (not for the dependencies).
add_library(vmsim_warnings INTERFACE)
target_compile_options(vmsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
if(VMSIM_WERROR)
  target_compile_options(vmsim_warnings INTERFACE -Werror)
endif()

# Where the shipped models and configs live, so tests and the app can find them.
set(VMSIM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(sweep)
add_subdirectory(render)
add_subdirectory(bench)  # before app: app links the KDL comparison when bench defined it
add_subdirectory(app)
if(VMSIM_PYTHON)
  add_subdirectory(python)
endif()

if(VMSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
