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

# --- doorgeom teach / state / fit articulation / eval teach ---
# (teaching-doors-drawers-ddd, docs/articulation.md): the bundled demonstration, a track, one
# doorgeom-synth demonstration as a fixture, and the failure exits.
if(DOORGEOM_BUILD_TESTS AND DOORGEOM_SYNTH_SOURCES)
  set(ddd_data ${CMAKE_CURRENT_SOURCE_DIR}/data/demonstration)
  set(ddd_out ${CMAKE_CURRENT_BINARY_DIR}/ddd)
  set(expect ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect_exit.cmake)
  file(MAKE_DIRECTORY ${ddd_out})
  add_test(NAME cli_teach_example COMMAND doorgeom_cli teach ${ddd_data} --json ${ddd_out}/model.json)
  set_tests_properties(cli_teach_example PROPERTIES FIXTURES_SETUP ddd_model
                       PASS_REGULAR_EXPRESSION "^door, size 0.018 x 0.4[6-9][0-9] x 0.5[6-9][0-9] m")
  add_test(NAME cli_state_example COMMAND doorgeom_cli state ${ddd_out}/model.json
           ${ddd_data}/000010_depth.png --camera ${ddd_data}/camera.json)
  # the truth at frame 10: 1.133 rad
  set_tests_properties(cli_state_example PROPERTIES FIXTURES_REQUIRED ddd_model
                       PASS_REGULAR_EXPRESSION "\"found\":true,\"state\":1\\.(0[5-9]|1[0-9]|2[01])")
  add_test(NAME cli_fit_articulation COMMAND doorgeom_cli fit articulation
           ${CMAKE_CURRENT_SOURCE_DIR}/data/track_door_arc.log --json ${ddd_out}/fit.json)
  set_tests_properties(cli_fit_articulation PROPERTIES
                       PASS_REGULAR_EXPRESSION "\"model\":\"revolute\".*\"radius_m\":0\\.35")
  set(ddd_ds ${CMAKE_CURRENT_BINARY_DIR}/eval_teach_dataset)
  add_test(NAME cli_eval_teach_dataset
           COMMAND doorgeom_synth --preset demonstration --count 16 --start 64 --seed 1 --pcd none --out ${ddd_ds})
  set_tests_properties(cli_eval_teach_dataset PROPERTIES FIXTURES_SETUP ddd_ds)
  add_test(NAME cli_eval_teach COMMAND doorgeom_cli eval teach ${ddd_ds})
  set_tests_properties(cli_eval_teach PROPERTIES FIXTURES_REQUIRED ddd_ds
                       PASS_REGULAR_EXPRESSION "wardrobe door +door +door .*all: 1 sequences")
  add_test(NAME cli_teach_no_camera
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;teach;${ddd_ds}"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=camera.json is required" -P ${expect})
  set_tests_properties(cli_teach_no_camera PROPERTIES FIXTURES_REQUIRED ddd_ds)
  file(MAKE_DIRECTORY ${ddd_out}/two_frames)
  file(WRITE ${ddd_out}/two_frames/camera.json "{\"width\": 320, \"height\": 240, \"fx\": 262.5, \"fy\": 262.5, \"cx\": 159.75, \"cy\": 119.75}\n")
  configure_file(${ddd_data}/000000_depth.png ${ddd_out}/two_frames/000000_depth.png COPYONLY)
  configure_file(${ddd_data}/000001_depth.png ${ddd_out}/two_frames/000001_depth.png COPYONLY)
  add_test(NAME cli_teach_two_frames
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;teach;${ddd_out}/two_frames"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=needs at least 3" -P ${expect})
  file(MAKE_DIRECTORY ${ddd_out}/sizes)
  file(WRITE ${ddd_out}/sizes/camera.json "{\"width\": 320, \"height\": 240, \"fx\": 262.5, \"fy\": 262.5, \"cx\": 159.75, \"cy\": 119.75}\n")
  configure_file(${ddd_data}/000000_depth.png ${ddd_out}/sizes/000000_depth.png COPYONLY)
  configure_file(${ddd_data}/000001_depth.png ${ddd_out}/sizes/000001_depth.png COPYONLY)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png ${ddd_out}/sizes/000002_depth.png COPYONLY)
  add_test(NAME cli_teach_different_sizes
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;teach;${ddd_out}/sizes"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=000002_depth.png" -P ${expect})
  add_test(NAME cli_fit_articulation_missing
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;fit;articulation;${ddd_out}/no_such.log"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=cannot read" -P ${expect})
endif()
