# SPDX-License-Identifier: BSD-3-Clause
# Example programs and the `doorgeom` command-line tool. Image files are read and written with
# Debian's libstb-dev here only; the library itself stays free of I/O dependencies.
if(NOT DOORGEOM_STB_INCLUDE_DIR)
  message(WARNING "libstb-dev not found: the doorgeom tools are not built (apt-get install libstb-dev)")
  return()
endif()

add_library(doorgeom_tool_io STATIC common/image_io.cpp)
target_include_directories(doorgeom_tool_io SYSTEM PRIVATE ${DOORGEOM_STB_INCLUDE_DIR})
target_include_directories(doorgeom_tool_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(doorgeom_tool_io PUBLIC doorgeom::doorgeom PRIVATE doorgeom_project_options)

add_executable(core_demo core_demo.cpp)
target_link_libraries(core_demo PRIVATE doorgeom_tool_io doorgeom_project_options)

# The doorgeom tool: every examples/doorgeom/*.cpp is a subcommand that registers itself.
file(GLOB DOORGEOM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/doorgeom/*.cpp)
add_executable(doorgeom_cli ${DOORGEOM_CLI_SOURCES})
set_target_properties(doorgeom_cli PROPERTIES OUTPUT_NAME doorgeom)
target_link_libraries(doorgeom_cli PRIVATE doorgeom_tool_io doorgeom_project_options)
if(DOORGEOM_INSTALL)
  install(TARGETS doorgeom_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# doorgeom-synth: the synthetic dataset writer (examples/synth/*.cpp), when present.
file(GLOB DOORGEOM_SYNTH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/synth/*.cpp)
if(DOORGEOM_SYNTH_SOURCES)
  add_executable(doorgeom_synth ${DOORGEOM_SYNTH_SOURCES})
  set_target_properties(doorgeom_synth PROPERTIES OUTPUT_NAME doorgeom-synth)
  target_link_libraries(doorgeom_synth PRIVATE doorgeom_tool_io doorgeom_project_options)
  if(DOORGEOM_INSTALL)
    install(TARGETS doorgeom_synth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()
