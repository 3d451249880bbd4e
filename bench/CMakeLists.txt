# SPDX-License-Identifier: BSD-3-Clause
# One Google Benchmark binary for every bench/bench_*.cpp; OpenCV and PCL peers are compiled in
# when found (DOORGEOM_HAVE_OPENCV / DOORGEOM_HAVE_PCL) and run side by side with doorgeom.
find_package(benchmark REQUIRED)
file(GLOB DOORGEOM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(doorgeom_bench ${DOORGEOM_BENCH_SOURCES})
target_link_libraries(doorgeom_bench PRIVATE doorgeom::doorgeom doorgeom_project_options
                      benchmark::benchmark_main)
if(NOT CMAKE_BUILD_TYPE OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  message(STATUS "doorgeom_bench: build with -DCMAKE_BUILD_TYPE=Release for meaningful figures")
endif()
if(OpenCV_FOUND)
  target_link_libraries(doorgeom_bench PRIVATE ${OpenCV_LIBS})
  target_include_directories(doorgeom_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(doorgeom_bench PRIVATE DOORGEOM_HAVE_OPENCV=1)
endif()
if(PCL_FOUND)
  target_link_libraries(doorgeom_bench PRIVATE ${PCL_LIBRARIES})
  target_include_directories(doorgeom_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(doorgeom_bench PRIVATE DOORGEOM_HAVE_PCL=1)
endif()
