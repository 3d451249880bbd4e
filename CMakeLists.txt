# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)

# Master-project detection must happen before project() sets PROJECT_NAME.
if(NOT DEFINED PROJECT_NAME)
  set(DOORGEOM_MASTER_PROJECT ON)
else()
  set(DOORGEOM_MASTER_PROJECT OFF)
endif()

project(doorgeom VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only door-detection geometry for robotics perception")

option(DOORGEOM_BUILD_TESTS "Build the unit tests" ${DOORGEOM_MASTER_PROJECT})
option(DOORGEOM_BUILD_BENCH "Build the Google Benchmark binary" ${DOORGEOM_MASTER_PROJECT})
option(DOORGEOM_BUILD_EXAMPLES "Build the example tools" ${DOORGEOM_MASTER_PROJECT})
option(DOORGEOM_INSTALL "Generate the install target" ${DOORGEOM_MASTER_PROJECT})
option(DOORGEOM_WERROR "Treat warnings as errors on doorgeom's own targets" OFF)
set(DOORGEOM_SANITIZE "" CACHE STRING "Sanitizers for doorgeom's own targets, e.g. address,undefined")
# Development builds of one area: keeps only the test and benchmark sources whose file name matches
# this regex (e.g. "rgbd|angle_filter"). Empty (the default): all of them.
set(DOORGEOM_SOURCE_FILTER "" CACHE STRING "Regex on test/bench file names to build (empty: all)")

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

include(GNUInstallDirs)

add_library(doorgeom INTERFACE)
add_library(doorgeom::doorgeom ALIAS doorgeom)
target_compile_features(doorgeom INTERFACE cxx_std_17)
target_include_directories(doorgeom INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(doorgeom INTERFACE Eigen3::Eigen)

# The synthetic scene generator (<doorgeom/synth.hpp>): the same header tree, its own target so
# that a project says when it uses the generator; it is not in the umbrella header.
add_library(doorgeom_synth_headers INTERFACE)
add_library(doorgeom::synth ALIAS doorgeom_synth_headers)
set_target_properties(doorgeom_synth_headers PROPERTIES EXPORT_NAME synth)
target_link_libraries(doorgeom_synth_headers INTERFACE doorgeom)

# Flags for doorgeom's own executables (tests, benchmarks, examples); never leaked to consumers.
add_library(doorgeom_project_options INTERFACE)
target_compile_options(doorgeom_project_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<BOOL:${DOORGEOM_WERROR}>>:-Werror>)
if(DOORGEOM_SANITIZE)
  target_compile_options(doorgeom_project_options INTERFACE
    -fsanitize=${DOORGEOM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(doorgeom_project_options INTERFACE -fsanitize=${DOORGEOM_SANITIZE})
  # Under AddressSanitizer Eigen stops trusting malloc's 16-byte alignment and switches to its own
  # offset-pointer allocator, so a PCL cloud allocated inside the (unsanitized) PCL libraries
  # would be freed the wrong way by sanitized code. ASan's malloc is 16-byte aligned on 64-bit
  # glibc, so restore the library's setting; sanitized and unsanitized code then agree.
  if(DOORGEOM_SANITIZE MATCHES "address" AND CMAKE_SIZEOF_VOID_P EQUAL 8)
    target_compile_definitions(doorgeom_project_options INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
endif()

if(DOORGEOM_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/doorgeom DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS doorgeom doorgeom_synth_headers EXPORT doorgeomTargets)
  install(EXPORT doorgeomTargets NAMESPACE doorgeom::
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/doorgeom)
  configure_package_config_file(cmake/doorgeomConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/doorgeomConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/doorgeom)
  # Header-only: the version file must not pin the consumer's pointer size.
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/doorgeomConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/doorgeomConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/doorgeomConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/doorgeom)
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/doorgeom)
endif()

# Optional peers, detected once for tests, benchmarks and examples alike.
if(DOORGEOM_BUILD_TESTS OR DOORGEOM_BUILD_BENCH OR DOORGEOM_BUILD_EXAMPLES)
  # imgcodecs (cv::imread in the OpenCV tests) and ximgproc (FastLineDetector, EdgeDrawing peers in
  # the benchmarks) are optional: OpenCV_LIBS lists them when they are installed.
  find_package(OpenCV QUIET COMPONENTS core imgproc OPTIONAL_COMPONENTS imgcodecs ximgproc)
  # Debian 12's PCL pulls in VTK, whose exported targets name MPI::MPI_C: give it C and MPI.
  include(CheckLanguage)
  check_language(C)
  if(CMAKE_C_COMPILER)
    enable_language(C)
    find_package(MPI QUIET COMPONENTS C)
  endif()
  find_package(PCL QUIET COMPONENTS common io filters features segmentation surface search kdtree)
  find_path(DOORGEOM_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb)
  find_package(Python3 QUIET COMPONENTS Interpreter)
  message(STATUS "doorgeom peers: OpenCV=${OpenCV_FOUND} PCL=${PCL_FOUND} stb=${DOORGEOM_STB_INCLUDE_DIR}")
endif()

if(DOORGEOM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DOORGEOM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DOORGEOM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
