# SPDX-License-Identifier: BSD-3-Clause
# Example programs. PNG/JPEG I/O uses Debian's libstb-dev here only; the library stays I/O-free.
add_executable(core_demo core_demo.cpp)
target_link_libraries(core_demo PRIVATE doorgeom::doorgeom doorgeom_project_options)
if(DOORGEOM_STB_INCLUDE_DIR)
  target_include_directories(core_demo SYSTEM PRIVATE ${DOORGEOM_STB_INCLUDE_DIR})
  target_compile_definitions(core_demo PRIVATE DOORGEOM_HAVE_STB=1)
endif()
