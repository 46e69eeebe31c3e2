cmake_minimum_required(VERSION 3.25)
# C is needed by the CMake scripts of PCL and MPI (toolchain.md).
project(parkrl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 warns falsely on std::string concatenation (GCC bug 105329).
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(pugixml CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(SUMO CONFIG REQUIRED HINTS /usr/share/sumo/cmake)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)  # name components (toolchain.md)

# Every folder is a library whose link line states what it may use (DESIGN.md).
add_subdirectory(src/core)
add_subdirectory(src/sumo)
add_subdirectory(src/scenario)
add_subdirectory(src/sim)
add_subdirectory(src/render)
add_subdirectory(src/cli)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
