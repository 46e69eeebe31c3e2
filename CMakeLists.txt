cmake_minimum_required(VERSION 3.25)
# C is needed by the CMake scripts of PCL and MPI (docs/toolchain.md).
project(parkrl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# AVX2 + FMA make the Eigen MLPs about 3x faster than generic x86-64
# (docs/toolchain.md); on by default when the building CPU has them.
set(parkrl_has_avx2 OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND EXISTS /proc/cpuinfo)
  file(READ /proc/cpuinfo parkrl_cpuinfo)
  if(parkrl_cpuinfo MATCHES " avx2 " AND parkrl_cpuinfo MATCHES " fma ")
    set(parkrl_has_avx2 ON)
  endif()
endif()
option(PARKRL_AVX2 "compile with -mavx2 -mfma" ${parkrl_has_avx2})
if(PARKRL_AVX2)
  add_compile_options(-mavx2 -mfma)
endif()
# Eigen would split large products over OpenMP threads wherever -fopenmp is
# on, and the split changes the last bits with the thread count: parkrl's
# parallelism is its own (envs, SAC's twin critics), Eigen stays serial.
add_compile_definitions(EIGEN_DONT_PARALLELIZE)
# nlohmann's exceptions name the JSON pointer of the value they are about,
# which core/json_text.h turns into the value's line in the file.
add_compile_definitions(JSON_DIAGNOSTICS=1)
# libFuzzer targets (tests/fuzz, tools/fuzz.sh): clang only; every library
# is instrumented for coverage and built with ASan and UBSan.
option(PARKRL_FUZZ "build the libFuzzer targets (clang)" OFF)
if(PARKRL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# GCC 12 warns falsely on std::string concatenation (GCC bug 105329).
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
# With JSON_DIAGNOSTICS, GCC before 15 warns falsely that nlohmann's object
# map is read outside its storage (-Warray-bounds in stl_tree.h; nlohmann/json
# issue 3808, closed as a compiler bug). The sanitizer build checks bounds for real.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 15)
  add_compile_options(-Wno-array-bounds)
endif()

# The Python module (src/python) links every library into one shared
# object, so they are all position-independent; without semantic
# interposition GCC inlines across a library's functions as it does without PIC.
option(PARKRL_PYTHON "build the Python package parkrl (pybind11)" ON)
if(PARKRL_PYTHON AND NOT PARKRL_FUZZ)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(pugixml CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(SUMO CONFIG REQUIRED HINTS /usr/share/sumo/cmake)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math (Student t for Welch tests)
find_package(Threads REQUIRED)
option(PARKRL_MPI "data-parallel training over MPI when an MPI is found" ON)
if(PARKRL_MPI)
  find_package(MPI COMPONENTS CXX)  # MPI::MPI_CXX (docs/toolchain.md)
  message(STATUS "parkrl: MPI ${MPI_CXX_FOUND} (${MPI_CXX_LIBRARY_VERSION_STRING})")
endif()
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)  # name components (docs/toolchain.md)
find_package(ompl 1.5 REQUIRED)  # Reeds-Shepp curves (src/plan); no imported target, only OMPL_* variables

# Headers under a module's internal/ folder are that library's own (they name
# heavy dependencies or implementation types): reachable only from its
# sources, which include them by bare name. tests/layout checks no one else does.
function(parkrl_internal_headers target)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
endfunction()

# Every folder is a library whose link line states what it may use (docs/architecture.md).
add_subdirectory(src/core)
add_subdirectory(src/sumo)
add_subdirectory(src/scenario)
add_subdirectory(src/sim)
add_subdirectory(src/plan)
add_subdirectory(src/env)
add_subdirectory(src/render)
add_subdirectory(trainer)
add_subdirectory(src/cli)

# The Python package (docs/python.md): Debian's interpreter, whose
# dist-packages hold numpy and torch, unless one is named.
if(PARKRL_PYTHON AND NOT PARKRL_FUZZ)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  set(PARKRL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
  add_subdirectory(src/python)
endif()

if(PARKRL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
