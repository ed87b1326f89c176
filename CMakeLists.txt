cmake_minimum_required(VERSION 3.18)
project(wsd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# On by default: the vectorised kernels (src/wsd/kernels) are 5-7x faster with this CPU's vector
# units; only they get -march=native, so the rest of wsd keeps the code generation of Debian's
# prebuilt OMPL and Ceres (docs/architecture.md, "Build").
option(WSD_NATIVE "Compile the kernels of src/wsd/kernels for this machine's CPU (-march=native)" ON)
option(WSD_WERROR "Treat compiler warnings as errors" OFF)
option(WSD_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WSD_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(WSD_BUILD_PYTHON "Build the wsd Python module (pybind11; off when pybind11 is not found)" ON)
option(WSD_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang; instruments everything with ASan + UBSan)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Every dependency is a Debian package and required: the build fails here, early, when one is missing.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization filesystem system)
find_package(Ceres 2 REQUIRED)
find_package(NLopt REQUIRED)
find_package(ompl REQUIRED)
find_package(urdfdom REQUIRED)
enable_language(C)  # FindHDF5 probes the C library with a C compiler
find_package(HDF5 REQUIRED COMPONENTS C)  # the capability maps' files (src/wsd/reach)
if(WSD_BUILD_TESTS OR WSD_BUILD_BENCH)
  # orocos-KDL and kdl_parser: the independent FK peer of the tests and benchmarks (kdl_parser's
  # own CMake config needs ROS's ament tooling, so its library is found directly).
  find_package(orocos_kdl REQUIRED)
  find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
endif()
if(WSD_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(WSD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
if(WSD_BUILD_PYTHON)
  # Debian's interpreter (numpy, pytest, pybind11 are Debian packages), not one earlier on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND OR NOT Python3_FOUND)
    message(STATUS "wsd: pybind11 or Python 3 not found, the Python module is not built")
    set(WSD_BUILD_PYTHON OFF)
  else()
    # The family libraries are linked into the module, a shared object: position-independent code,
    # without semantic interposition so that calls inside a library stay direct and inlinable as in
    # the default (PIE) build.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

# Compiler flags are set per target. wsd_target_flags(TARGET) gives a target the project's
# warnings (errors with WSD_WERROR, as CI builds). WSD_KERNEL_FLAGS: the code generation of the
# native kernels (src/wsd/kernels/CMakeLists.txt) and of their tests; no other target gets it.
set(WSD_KERNEL_FLAGS -fopenmp-simd $<$<BOOL:${WSD_NATIVE}>:-march=native>)
function(wsd_target_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # `#pragma omp simd` is a hint: GCC drops it silently where it cannot vectorise, clang warns
    # (-Wpass-failed; every such loop at -O1, where its loop vectoriser does not run: the sanitizer
    # build of scripts/asan-configure.sh). Speed is measured by the benchmarks, not by warnings.
    target_compile_options(${target} PRIVATE -Wno-pass-failed)
  endif()
  if(WSD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
if(WSD_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WSD_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library is instrumented for coverage and the sanitizers; only the fuzz targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The build description recorded in every results folder's meta.json: `git describe --always
# --dirty`, read at every build (not at configure time) into a generated header.
set(WSD_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(wsd_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${WSD_GENERATED_DIR}/wsd_git_describe.h
          -P ${PROJECT_SOURCE_DIR}/cmake/GitDescribe.cmake
  BYPRODUCTS ${WSD_GENERATED_DIR}/wsd_git_describe.h
  COMMENT "" VERBATIM)

# wsd_add_family(NAME [DEPS ...]): one static library per folder of src/wsd, built from every .cc in it.
function(wsd_add_family name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  add_library(wsd_${name} STATIC ${sources})
  target_include_directories(wsd_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
  target_link_libraries(wsd_${name} PUBLIC ${ARG_DEPS})
  wsd_target_flags(wsd_${name})
  set_property(GLOBAL APPEND PROPERTY WSD_FAMILY_LIBRARIES wsd_${name})  # installed by cmake/WsdInstall.cmake
endfunction()

add_subdirectory(src/wsd)
if(WSD_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/WsdInstall.cmake)
if(WSD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WSD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WSD_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
