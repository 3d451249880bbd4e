# SPDX-License-Identifier: BSD-3-Clause
# Example programs and the `doorgeom` command-line tool. Image files are read and written with
# Debian's libstb-dev here only; the library itself stays free of I/O dependencies.
if(NOT DOORGEOM_STB_INCLUDE_DIR)
  message(WARNING "libstb-dev not found: the doorgeom tools are not built (apt-get install libstb-dev)")
  return()
endif()

# The tools parse options with CLI11 and read and write JSON with nlohmann-json (Debian's
# libcli11-dev, nlohmann-json3-dev); the library itself uses neither.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(doorgeom_tool_io STATIC common/image_io.cpp common/depth_io.cpp common/output_file.cpp)
target_include_directories(doorgeom_tool_io SYSTEM PRIVATE ${DOORGEOM_STB_INCLUDE_DIR})
target_include_directories(doorgeom_tool_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(doorgeom_tool_io PUBLIC doorgeom::doorgeom CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE doorgeom_project_options)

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

# CTests of the tools: `doorgeom eval lines` on a small dataset that doorgeom-synth writes first
# (a fixture), and its failure exits.
if(DOORGEOM_BUILD_TESTS AND DOORGEOM_SYNTH_SOURCES)
  set(eval_ds ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_dataset)
  add_test(NAME cli_eval_lines_dataset
           COMMAND doorgeom_synth --preset corridor_door_views --count 4 --seed 1 --pcd none --out ${eval_ds})
  set_tests_properties(cli_eval_lines_dataset PROPERTIES FIXTURES_SETUP eval_lines_ds)
  # 4 frames with 3 in-scope doors (the truth, independent of the detector); then the table row.
  set(row "all +4 +3 +[0-9]+ +[0-9]+ +[0-9]+ +[0-9]+ +[0-9]+ +[01]\\.[0-9][0-9][0-9] +[01]\\.[0-9][0-9][0-9]")
  add_test(NAME cli_eval_lines_improved COMMAND doorgeom_cli eval lines ${eval_ds})
  set_tests_properties(cli_eval_lines_improved PROPERTIES FIXTURES_REQUIRED eval_lines_ds
                       PASS_REGULAR_EXPRESSION "preset improved.*640x320 +2 .*640x480 +2 .*${row}")
  add_test(NAME cli_eval_lines_paper COMMAND doorgeom_cli eval lines ${eval_ds} --preset paper
           --json ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_paper.json)
  set_tests_properties(cli_eval_lines_paper PROPERTIES FIXTURES_REQUIRED eval_lines_ds
                       PASS_REGULAR_EXPRESSION "preset paper.*${row}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_params.json "{\"preset\": \"paper\", \"fill_ratio_min\": 0.7}\n")
  add_test(NAME cli_eval_lines_params COMMAND doorgeom_cli eval lines ${eval_ds}
           --params ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_params.json)
  set_tests_properties(cli_eval_lines_params PROPERTIES FIXTURES_REQUIRED eval_lines_ds
                       PASS_REGULAR_EXPRESSION "preset paper.*${row}")
  add_test(NAME cli_eval_lines_truth_segments COMMAND doorgeom_cli eval lines ${eval_ds} --segments truth)
  set_tests_properties(cli_eval_lines_truth_segments PROPERTIES FIXTURES_REQUIRED eval_lines_ds
                       PASS_REGULAR_EXPRESSION "segments from the ground truth.*${row}")
  # corridor_frameless: 4 frames with 2 framed glazed and 2 frameless glazed doors in scope (the
  # truth's has_frame / glass, independent of the detector), counted per kind by --by-kind.
  set(frameless_ds ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_frameless)
  add_test(NAME cli_eval_lines_frameless_dataset
           COMMAND doorgeom_synth --preset corridor_frameless --count 4 --seed 1 --pcd none --out ${frameless_ds})
  set_tests_properties(cli_eval_lines_frameless_dataset PROPERTIES FIXTURES_SETUP eval_lines_frameless_ds)
  add_test(NAME cli_eval_lines_by_kind COMMAND doorgeom_cli eval lines ${frameless_ds} --by-kind)
  set_tests_properties(cli_eval_lines_by_kind PROPERTIES FIXTURES_REQUIRED eval_lines_frameless_ds
                       PASS_REGULAR_EXPRESSION "corridor_frameless, 4 frames.*\nframed +0 +0 .*\nframed, glazed +2 +[0-2] .*\nframeless +0 +0 .*\nframeless, glazed +2 +[0-2] ")
  set(expect ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect_exit.cmake)
  add_test(NAME cli_eval_lines_bad_segments
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;lines;${eval_ds};--segments;hough"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=--segments must be lsd or truth" -P ${expect})
  set_tests_properties(cli_eval_lines_bad_segments PROPERTIES FIXTURES_REQUIRED eval_lines_ds)
  add_test(NAME cli_eval_lines_bad_dir
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;lines;${CMAKE_CURRENT_BINARY_DIR}/no_such_dataset"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=not a doorgeom-synth dataset" -P ${expect})
  add_test(NAME cli_eval_lines_bad_preset
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;lines;${eval_ds};--preset;fast"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=--preset must be paper or improved" -P ${expect})
  set_tests_properties(cli_eval_lines_bad_preset PROPERTIES FIXTURES_REQUIRED eval_lines_ds)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_bad_params.json "{\"fill_ratio_min\": 2}\n")
  add_test(NAME cli_eval_lines_bad_params
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;lines;${eval_ds};--params;${CMAKE_CURRENT_BINARY_DIR}/eval_lines_bad_params.json"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=fill_ratio_min" -P ${expect})
  set_tests_properties(cli_eval_lines_bad_params PROPERTIES FIXTURES_REQUIRED eval_lines_ds)
  add_test(NAME cli_eval_lines_no_dir
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;lines"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=usage: doorgeom eval lines" -P ${expect})
endif()

# --- robustness: malformed input to the tools (docs/robustness.md) ---
# examples/tests/robustness.py makes each case's inputs at test time (PNG chunks, PGM, PCD, JSON
# written byte by byte with Python's standard library) and checks exit status 2, one line on
# stderr and nothing left behind; one test per defect class.
if(DOORGEOM_BUILD_TESTS AND DOORGEOM_SYNTH_SOURCES AND Python3_Interpreter_FOUND)
  set(robust_ds ${CMAKE_CURRENT_BINARY_DIR}/robustness_dataset)
  add_test(NAME cli_robustness_dataset
           COMMAND doorgeom_synth --preset corridor_door_views --count 2 --seed 3 --pcd none --out ${robust_ds})
  set_tests_properties(cli_robustness_dataset PROPERTIES FIXTURES_SETUP robustness_ds)
  foreach(case png_null_failure_reason png_chunk_length pixel_limit pcd_sizes voxel_overflow json_casts write_errors
               nothing_half_written leaf_json_escaped exit_codes json_reader_strict pcd_strict
               eval_leaf_index synth_write_errors)
    add_test(NAME cli_robustness_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/robustness.py ${case}
                     $<TARGET_FILE:doorgeom_cli> $<TARGET_FILE:doorgeom_synth> ${robust_ds}
                     ${CMAKE_CURRENT_BINARY_DIR}/robustness)
    set_tests_properties(cli_robustness_${case} PROPERTIES FIXTURES_REQUIRED robustness_ds
                         PASS_REGULAR_EXPRESSION "PASS ${case}" TIMEOUT 300)
  endforeach()
endif()
# --- end robustness ---
