# SPDX-License-Identifier: BSD-3-Clause
# Tests: one GoogleTest binary for the core library (every tests/test_*.cpp), one per optional peer
# (tests/test_*_opencv.cpp, tests/test_*_pcl.cpp), Python peer checks, header self-containment,
# a strict-warnings translation unit, compile-fail tests for adapters, and consumer projects.
find_package(GTest REQUIRED)
include(GoogleTest)

set(DOORGEOM_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real sensor data for optional checks (skipped when absent)")

file(GLOB DOORGEOM_ALL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(DOORGEOM_SOURCE_FILTER)
  list(FILTER DOORGEOM_ALL_TESTS INCLUDE REGEX "${DOORGEOM_SOURCE_FILTER}")
endif()
set(DOORGEOM_CORE_TESTS "")
set(DOORGEOM_OPENCV_TESTS "")
set(DOORGEOM_PCL_TESTS "")
foreach(src IN LISTS DOORGEOM_ALL_TESTS)
  if(src MATCHES "_opencv\\.cpp$")
    list(APPEND DOORGEOM_OPENCV_TESTS ${src})
  elseif(src MATCHES "_pcl\\.cpp$")
    list(APPEND DOORGEOM_PCL_TESTS ${src})
  elseif(NOT src MATCHES "test_strict_umbrella\\.cpp$")
    list(APPEND DOORGEOM_CORE_TESTS ${src})
  endif()
endforeach()

# The test sources compile in batches (CMake's unity build): a header-only library's inline
# functions are compiled once a batch rather than once a file, which halves the build. Each test
# file keeps its names in a namespace named after the file, so files do not clash in a batch.
# DOORGEOM_TEST_BATCH=1 compiles every file on its own (the default when DOORGEOM_SOURCE_FILTER
# picks files, for quick rebuilds of one file while working on it).
if(DOORGEOM_SOURCE_FILTER)
  set(DOORGEOM_TEST_BATCH_DEFAULT 1)
else()
  set(DOORGEOM_TEST_BATCH_DEFAULT 8)
endif()
set(DOORGEOM_TEST_BATCH ${DOORGEOM_TEST_BATCH_DEFAULT} CACHE STRING
    "Test sources compiled together in one translation unit (1: each on its own)")
# Files that must stay alone: one defines NDEBUG before its includes, one specializes
# doorgeom::point_traits at namespace scope.
set_source_files_properties(test_core_check_asserts.cpp test_core_cloud_view.cpp
                            support/allocation_counter.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Every test binary links the allocation counter (tests/support), which replaces global new/delete
# so that tests can prove a hot path allocates nothing. Under ASan the sanitizer's own allocator
# (and ThreadSanitizer's) must stay in charge, so the replacement is left out there and those
# checks skip.
function(doorgeom_test_binary name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  if(DOORGEOM_SANITIZE MATCHES "address|thread")
    target_compile_definitions(${name} PRIVATE DOORGEOM_NO_ALLOCATION_COUNTER=1)
  else()
    target_sources(${name} PRIVATE support/allocation_counter.cpp)
  endif()
  target_link_libraries(${name} PRIVATE doorgeom::doorgeom doorgeom::synth doorgeom_project_options GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DOORGEOM_SHARED_DATA_DIR="${DOORGEOM_SHARED_DATA_DIR}"
    DOORGEOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(DOORGEOM_TEST_BATCH GREATER 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${DOORGEOM_TEST_BATCH})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

doorgeom_test_binary(doorgeom_tests ${DOORGEOM_CORE_TESTS})

# A test binary linked to an optional peer library (OpenCV, PCL), or one skipped placeholder
# test saying that the peer was not found.
function(doorgeom_peer_test_binary name peer)
  cmake_parse_arguments(ARG "" "DEFINE" "SOURCES;LIBS;INCLUDES" ${ARGN})
  string(TOLOWER "${peer}" lower)
  if(${peer}_FOUND AND ARG_SOURCES)
    doorgeom_test_binary(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS})
    target_include_directories(${name} SYSTEM PRIVATE ${ARG_INCLUDES})
    target_compile_definitions(${name} PRIVATE ${ARG_DEFINE}=1)
  else()
    add_test(NAME ${lower}_tests_skipped
             COMMAND ${CMAKE_COMMAND} -E echo "${peer} not found: ${peer} peer tests skipped")
    set_tests_properties(${lower}_tests_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endif()
endfunction()

doorgeom_peer_test_binary(doorgeom_tests_opencv OpenCV DEFINE DOORGEOM_HAVE_OPENCV
                          SOURCES ${DOORGEOM_OPENCV_TESTS} LIBS ${OpenCV_LIBS} INCLUDES ${OpenCV_INCLUDE_DIRS})
doorgeom_peer_test_binary(doorgeom_tests_pcl PCL DEFINE DOORGEOM_HAVE_PCL
                          SOURCES ${DOORGEOM_PCL_TESTS} LIBS ${PCL_LIBRARIES} INCLUDES ${PCL_INCLUDE_DIRS})

# --- Every public header compiles on its own. ----------------------------------------------------
# (DOORGEOM_HEADER_CHECKS=OFF leaves out these translation units, one per header, as CI's second
# compiler does: the first one has checked them.)
option(DOORGEOM_HEADER_CHECKS "Compile every public header on its own" ON)
if(DOORGEOM_HEADER_CHECKS)
  file(GLOB_RECURSE DOORGEOM_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
       ${PROJECT_SOURCE_DIR}/include/doorgeom/*.hpp)
  set(DOORGEOM_HEADER_TUS "")
  set(DOORGEOM_OPENCV_HEADER_TUS "")
  set(DOORGEOM_PCL_HEADER_TUS "")
  foreach(h IN LISTS DOORGEOM_HEADERS)
    string(MAKE_C_IDENTIFIER "${h}" id)
    set(tu ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
    file(CONFIGURE OUTPUT ${tu} CONTENT "#include \"${h}\"\n#include \"${h}\"\nint ${id}_compiles() { return 0; }\n")
    if(h MATCHES "^doorgeom/adapters/opencv")
      list(APPEND DOORGEOM_OPENCV_HEADER_TUS ${tu})
    elseif(h MATCHES "^doorgeom/adapters/pcl")
      list(APPEND DOORGEOM_PCL_HEADER_TUS ${tu})
    else()
      list(APPEND DOORGEOM_HEADER_TUS ${tu})
    endif()
  endforeach()
  add_library(doorgeom_header_check OBJECT ${DOORGEOM_HEADER_TUS})
  target_link_libraries(doorgeom_header_check PRIVATE doorgeom::doorgeom doorgeom_project_options)
  if(OpenCV_FOUND)
    add_library(doorgeom_header_check_opencv OBJECT ${DOORGEOM_OPENCV_HEADER_TUS})
    target_link_libraries(doorgeom_header_check_opencv PRIVATE doorgeom::doorgeom ${OpenCV_LIBS})
    target_include_directories(doorgeom_header_check_opencv SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  endif()
  if(PCL_FOUND)
    add_library(doorgeom_header_check_pcl OBJECT ${DOORGEOM_PCL_HEADER_TUS})
    target_link_libraries(doorgeom_header_check_pcl PRIVATE doorgeom::doorgeom ${PCL_LIBRARIES})
    target_include_directories(doorgeom_header_check_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  endif()
endif()

# --- The umbrella header under the strictest warnings, as an error. ------------------------------
add_executable(doorgeom_strict_umbrella test_strict_umbrella.cpp)
target_link_libraries(doorgeom_strict_umbrella PRIVATE doorgeom::doorgeom)
# Clang's -Wconversion also turns on -Wsign-conversion, which GCC's does not: both compilers check
# the same conversions.
target_compile_options(doorgeom_strict_umbrella PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror>
  $<$<CXX_COMPILER_ID:Clang>:-Wno-sign-conversion>)
add_test(NAME strict_umbrella COMMAND doorgeom_strict_umbrella)

# --- Compile-fail tests: an unadapted or half-adapted point type gives a readable error. ---------
foreach(cf unregistered_point incomplete_traits)
  add_executable(compile_fail_${cf} EXCLUDE_FROM_ALL compile_fail/${cf}.cpp)
  target_link_libraries(compile_fail_${cf} PRIVATE doorgeom::doorgeom)
  add_test(NAME compile_fail_${cf}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_${cf})
endforeach()
set_tests_properties(compile_fail_unregistered_point PROPERTIES
  PASS_REGULAR_EXPRESSION "doorgeom: specialize doorgeom::point_traits<T>")
set_tests_properties(compile_fail_incomplete_traits PROPERTIES
  PASS_REGULAR_EXPRESSION "doorgeom: point_traits<T> must provide")

# --- Consumer projects: find_package after install, and add_subdirectory. ------------------------
foreach(mode find_package subdirectory)
  add_test(NAME consumer_${mode}
    COMMAND ${CMAKE_COMMAND}
      -DMODE=${mode}
      -DDOORGEOM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DDOORGEOM_BINARY_DIR=${PROJECT_BINARY_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_${mode}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_${mode} PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "consumer ok")
endforeach()

# --- Python peers (Debian's python3-shapely, python3-sklearn): skipped with exit code 77. --------
add_executable(doorgeom_peer_dump peers/peer_dump.cpp)
target_link_libraries(doorgeom_peer_dump PRIVATE doorgeom::doorgeom doorgeom_project_options)
find_program(DOORGEOM_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DOORGEOM_SYSTEM_PYTHON)
  find_program(DOORGEOM_SYSTEM_PYTHON NAMES python3)
endif()
file(GLOB DOORGEOM_PY_PEERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/peers/test_*.py)
foreach(py IN LISTS DOORGEOM_PY_PEERS)
  get_filename_component(name ${py} NAME_WE)
  add_test(NAME peer_${name}
           COMMAND ${DOORGEOM_SYSTEM_PYTHON} ${py} $<TARGET_FILE:doorgeom_peer_dump>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(peer_${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
