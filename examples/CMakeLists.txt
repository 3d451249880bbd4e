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
target_link_libraries(doorgeom_tool_io PUBLIC doorgeom::doorgeom doorgeom::synth CLI11::CLI11 nlohmann_json::nlohmann_json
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

# Unit tests of the tools' own code (examples/tests/test_*.cpp), e.g. doorgeom-synth's dataset
# format; the library's tests never include examples/.
if(DOORGEOM_BUILD_TESTS AND DOORGEOM_SYNTH_SOURCES)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB DOORGEOM_TOOL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.cpp)
  add_executable(doorgeom_tool_tests ${DOORGEOM_TOOL_TESTS})
  target_include_directories(doorgeom_tool_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/synth)
  target_link_libraries(doorgeom_tool_tests PRIVATE doorgeom_tool_io doorgeom_project_options
                        GTest::gtest_main)
  gtest_discover_tests(doorgeom_tool_tests DISCOVERY_TIMEOUT 120)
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
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=DATASET_DIR is required" -P ${expect})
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
  foreach(case png_null_failure_reason png_chunk_length pnm_header_overflow pixel_limit pcd_sizes voxel_overflow json_casts write_errors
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
# --- detect hallway / eval hallway ---
if(TARGET doorgeom_synth)
  # 12 frames of one hallway_cases sweep (a recessed coloured door with markers)
  set(hallway_ds ${CMAKE_CURRENT_BINARY_DIR}/hallway_sweep_ds)
  add_test(NAME cli_hallway_dataset
           COMMAND doorgeom_synth --preset hallway_cases --count 12 --seed 1 --pcd none --out ${hallway_ds})
  set_tests_properties(cli_hallway_dataset PROPERTIES FIXTURES_SETUP hallway_ds)
  add_test(NAME cli_detect_hallway
           COMMAND doorgeom_cli detect hallway ${hallway_ds} --calibration ${hallway_ds}/000000_truth.json
                   --json ${CMAKE_CURRENT_BINARY_DIR}/hallway.json --panorama ${CMAKE_CURRENT_BINARY_DIR}/hallway.png)
  set_tests_properties(cli_detect_hallway PROPERTIES FIXTURES_REQUIRED hallway_ds
                       PASS_REGULAR_EXPRESSION "12 frames, right to left, panorama [0-9]+x[0-9]+, 1 doorway")
  add_test(NAME cli_detect_hallway_paper
           COMMAND doorgeom_cli detect hallway ${hallway_ds} --preset paper)
  set_tests_properties(cli_detect_hallway_paper PROPERTIES FIXTURES_REQUIRED hallway_ds
                       PASS_REGULAR_EXPRESSION "12 frames")
  add_test(NAME cli_eval_hallway COMMAND doorgeom_cli eval hallway ${hallway_ds})
  set_tests_properties(cli_eval_hallway PROPERTIES FIXTURES_REQUIRED hallway_ds
                       PASS_REGULAR_EXPRESSION "registration: 11 pairs.*recessed, coloured +1 +1 +1 +0")
  set(expect ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect_exit.cmake)
  add_test(NAME cli_detect_hallway_no_frames
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;detect;hallway;${CMAKE_CURRENT_SOURCE_DIR}/tests"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=no frames" -P ${expect})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hallway_unpaired)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hallway_unpaired/000000_depth.png "")
  add_test(NAME cli_detect_hallway_unpaired
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;detect;hallway;${CMAKE_CURRENT_BINARY_DIR}/hallway_unpaired"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=unpaired frames" -P ${expect})
  add_test(NAME cli_detect_hallway_bad_preset
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;detect;hallway;${hallway_ds};--preset;fast"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=--preset must be paper or improved" -P ${expect})
  set_tests_properties(cli_detect_hallway_bad_preset PROPERTIES FIXTURES_REQUIRED hallway_ds)
  add_test(NAME cli_eval_hallway_bad_dir
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;hallway;${CMAKE_CURRENT_BINARY_DIR}/no_such_dataset"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=cannot read" -P ${expect})
  # the bundled example sweep (examples/data/hallway, see examples/data/README.md)
  add_test(NAME cli_detect_hallway_bundled
           COMMAND doorgeom_cli detect hallway ${CMAKE_CURRENT_SOURCE_DIR}/data/hallway
                   --calibration ${CMAKE_CURRENT_SOURCE_DIR}/data/hallway/calibration.json)
  set_tests_properties(cli_detect_hallway_bundled PROPERTIES PASS_REGULAR_EXPRESSION "12 frames, .*1 doorway")
endif()

# --- doorgeom detect rgbd / eval rgbd ---
# `detect rgbd` on the bundled example pair (two open doors), its failure exits, and `eval rgbd`
# on a small open_doors_rgbd set that doorgeom-synth writes first (a fixture).
if(DOORGEOM_BUILD_TESTS AND DOORGEOM_SYNTH_SOURCES)
  set(rgbd_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set(rgbd_rgb ${rgbd_data}/open_doors_rgbd_7_4_rgb.png)
  set(rgbd_depth ${rgbd_data}/open_doors_rgbd_7_4_depth.png)
  set(rgbd_expect ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect_exit.cmake)
  add_test(NAME cli_detect_rgbd_example COMMAND doorgeom_cli detect rgbd ${rgbd_rgb} ${rgbd_depth}
           --overlay ${CMAKE_CURRENT_BINARY_DIR}/rgbd_overlay.png)
  set_tests_properties(cli_detect_rgbd_example PROPERTIES
                       PASS_REGULAR_EXPRESSION "\"kind\": \"open_door\".*\"kind\": \"open_door\".*\"width\": 600")
  add_test(NAME cli_detect_rgbd_paper COMMAND doorgeom_cli detect rgbd ${rgbd_rgb} ${rgbd_depth}
           --preset paper)
  set_tests_properties(cli_detect_rgbd_paper PROPERTIES PASS_REGULAR_EXPRESSION "\"preset\": \"paper\"")
  add_test(NAME cli_detect_rgbd_missing_file
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;detect;rgbd;${rgbd_rgb};${rgbd_data}/no_such_depth.pfm"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=no_such_depth.pfm" -P ${rgbd_expect})
  add_test(NAME cli_detect_rgbd_channels
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;detect;rgbd;${rgbd_depth};${rgbd_depth}"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=3 or 4 channels" -P ${rgbd_expect})
  add_test(NAME cli_detect_rgbd_bad_preset
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;detect;rgbd;${rgbd_rgb};${rgbd_depth};--preset;best"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=--preset must be paper or improved" -P ${rgbd_expect})
  set(rgbd_ds ${CMAKE_CURRENT_BINARY_DIR}/eval_rgbd_dataset)
  add_test(NAME cli_eval_rgbd_dataset
           COMMAND doorgeom_synth --preset open_doors_rgbd --count 4 --seed 1 --pcd none --out ${rgbd_ds})
  set_tests_properties(cli_eval_rgbd_dataset PROPERTIES FIXTURES_SETUP eval_rgbd_ds)
  # frame 1 of the set is 400x600, the example 600x400
  add_test(NAME cli_detect_rgbd_size_mismatch
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;detect;rgbd;${rgbd_rgb};${rgbd_ds}/000001_depth.png"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=differ in size" -P ${rgbd_expect})
  set_tests_properties(cli_detect_rgbd_size_mismatch PROPERTIES FIXTURES_REQUIRED eval_rgbd_ds)
  set(rgbd_row "all +4 +[0-9]+ +[0-9]+ +[01]\\.[0-9][0-9][0-9] +[01]\\.[0-9][0-9][0-9]")
  add_test(NAME cli_eval_rgbd_improved COMMAND doorgeom_cli eval rgbd ${rgbd_ds}
           --json ${CMAKE_CURRENT_BINARY_DIR}/eval_rgbd.json)
  set_tests_properties(cli_eval_rgbd_improved PROPERTIES FIXTURES_REQUIRED eval_rgbd_ds
                       PASS_REGULAR_EXPRESSION "preset improved, depth from the files.*${rgbd_row}")
  add_test(NAME cli_eval_rgbd_exact_paper COMMAND doorgeom_cli eval rgbd ${rgbd_ds} --depth exact
           --preset paper)
  set_tests_properties(cli_eval_rgbd_exact_paper PROPERTIES FIXTURES_REQUIRED eval_rgbd_ds
                       PASS_REGULAR_EXPRESSION "preset paper, depth exact.*${rgbd_row}")
  add_test(NAME cli_eval_rgbd_bad_depth
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;rgbd;${rgbd_ds};--depth;guess"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=--depth must be file or exact" -P ${rgbd_expect})
  set_tests_properties(cli_eval_rgbd_bad_depth PROPERTIES FIXTURES_REQUIRED eval_rgbd_ds)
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
                       PASS_REGULAR_EXPRESSION "\"found\":true,\"schema\":\"doorgeom.part_state.v1\",\"state\":1\\.(0[5-9]|1[0-9]|2[01])")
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
  # the same sequence with its demonstrator: doorgeom-synth writes the person's masks, eval uses them
  set(ddd_people ${CMAKE_CURRENT_BINARY_DIR}/eval_teach_people)
  add_test(NAME cli_eval_teach_people_dataset
           COMMAND doorgeom_synth --preset demonstration_people --count 16 --start 64 --seed 1 --pcd none --out ${ddd_people})
  set_tests_properties(cli_eval_teach_people_dataset PROPERTIES FIXTURES_SETUP ddd_people)
  add_test(NAME cli_eval_teach_people_masks
           COMMAND ${CMAKE_COMMAND} -E cat ${ddd_people}/000064_mask.png)
  set_tests_properties(cli_eval_teach_people_masks PROPERTIES FIXTURES_REQUIRED ddd_people)
  add_test(NAME cli_eval_teach_people COMMAND doorgeom_cli eval teach ${ddd_people})
  set_tests_properties(cli_eval_teach_people PROPERTIES FIXTURES_REQUIRED ddd_people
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

# --- command line: --help, unknown options, presets, --dump-params, --up (docs/cli.md) ---
# Every command answers --help on stdout with exit status 0 and refuses an unknown option with
# exit status 2 and one line; `doorgeom detect` / `doorgeom eval` list their commands; every
# detect / eval command with parameter files round-trips `--dump-params` through `--params`.
if(DOORGEOM_BUILD_TESTS AND DOORGEOM_SYNTH_SOURCES)
  set(expect ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect_exit.cmake)
  set(cli $<TARGET_FILE:doorgeom_cli>)
  # each entry: the command's words | the arguments it requires (so that only the option is wrong)
  foreach(entry "segments|x.png" "detect;lines|" "eval;lines|" "detect;leaf|" "eval;leaf|"
                "detect;rgbd|a.png;b.png" "eval;rgbd|d" "detect;hallway|d" "eval;hallway|d"
                "teach|d" "state|m.json;d.png;--camera;c.json" "fit;articulation|t.log"
                "eval;teach|d")
    string(REGEX REPLACE "^[^|]*\\|" "" required "${entry}")
    string(REGEX REPLACE "\\|.*" "" cmd "${entry}")
    string(REPLACE ";" "_" name "${cmd}")
    string(REPLACE ";" " " words "${cmd}")
    add_test(NAME cli_help_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};${cmd};--help" -DEXPECT_STATUS=0
                     "-DEXPECT_STDOUT=doorgeom ${words}.*OPTIONS.*--help" -DEXPECT_NO_STDERR=ON
                     -P ${expect})
    add_test(NAME cli_unknown_option_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};${cmd};${required};--no-such-option" -DEXPECT_STATUS=2
                     "-DEXPECT_STDERR=--no-such-option.*doorgeom ${words} --help" -P ${expect})
  endforeach()
  add_test(NAME cli_help_synth
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_synth>;--help" -DEXPECT_STATUS=0
                   "-DEXPECT_STDOUT=--count [A-Z]+=1 .*--seed [A-Z]+=0 " -DEXPECT_NO_STDERR=ON -P ${expect})
  add_test(NAME cli_unknown_option_synth
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_synth>;--no-such-option" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=--no-such-option.*doorgeom-synth --help" -P ${expect})
  add_test(NAME cli_synth_no_out
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_synth>;--preset;corridor_lines" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=--preset and --out are required" -P ${expect})
  foreach(group detect eval)
    add_test(NAME cli_group_${group}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};${group}" -DEXPECT_STATUS=0
                     "-DEXPECT_STDOUT=doorgeom ${group} lines .*doorgeom ${group} rgbd" -DEXPECT_NO_STDERR=ON -P ${expect})
  endforeach()
  add_test(NAME cli_group_unknown
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;doors" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=unknown command 'detect doors'" -P ${expect})
  add_test(NAME cli_version COMMAND doorgeom_cli --version)
  set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "^doorgeom [0-9]+\\.[0-9]+")
  # presets: the same spelling everywhere; a wrong one names the option
  foreach(cmd "segments;${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png"
              "detect;lines;${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png" "detect;leaf;x.pcd"
              "eval;leaf;${CMAKE_CURRENT_BINARY_DIR}")
    list(GET cmd 0 first)
    list(LENGTH cmd n)
    set(name ${first})
    if(n GREATER 2)
      list(GET cmd 1 second)
      set(name ${first}_${second})
    endif()
    add_test(NAME cli_bad_preset_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};${cmd};--preset;fast" -DEXPECT_STATUS=2
                     "-DEXPECT_STDERR=--preset must be paper or improved, not 'fast'" -P ${expect})
  endforeach()
  add_test(NAME cli_detect_leaf_old_paper_flag
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;leaf;x.pcd;--paper" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=--paper" -P ${expect})
  add_test(NAME cli_segments_paper COMMAND doorgeom_cli segments
           ${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png --preset paper --smooth)
  set_tests_properties(cli_segments_paper PROPERTIES PASS_REGULAR_EXPRESSION "^[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+\n")
  add_test(NAME cli_segments_svg COMMAND doorgeom_cli segments
           ${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png --csv ${CMAKE_CURRENT_BINARY_DIR}/segments.csv
           --overlay ${CMAKE_CURRENT_BINARY_DIR}/segments.svg)
  set_tests_properties(cli_segments_svg PROPERTIES PASS_REGULAR_EXPRESSION "segments in .* \\(640x320\\)")
  add_test(NAME cli_segments_svg_content
           COMMAND ${CMAKE_COMMAND} -DFILE=${CMAKE_CURRENT_BINARY_DIR}/segments.svg
                   "-DPATTERN=^<svg .*<image .*<line x1=" -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/file_matches.cmake)
  set_tests_properties(cli_segments_svg_content PROPERTIES DEPENDS cli_segments_svg)
  add_test(NAME cli_detect_lines_svg COMMAND doorgeom_cli detect lines
           ${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png --rejected
           --overlay ${CMAKE_CURRENT_BINARY_DIR}/detect_lines.svg --json ${CMAKE_CURRENT_BINARY_DIR}/detect_lines.json)
  add_test(NAME cli_detect_lines_svg_legend
           COMMAND ${CMAKE_COMMAND} -DFILE=${CMAKE_CURRENT_BINARY_DIR}/detect_lines.svg
                   "-DPATTERN=<polygon .*<text [^>]*>0\\.[0-9][0-9]</text>.*doors \\(confidence\\).*rejected candidates"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/file_matches.cmake)
  set_tests_properties(cli_detect_lines_svg_legend PROPERTIES DEPENDS cli_detect_lines_svg)
  add_test(NAME cli_detect_lines_preset_paper COMMAND doorgeom_cli detect lines
           ${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png --preset paper)
  set_tests_properties(cli_detect_lines_preset_paper PROPERTIES
                       PASS_REGULAR_EXPRESSION "\"schema\": \"doorgeom.line_doors.v1\".*\"preset\": \"paper\"")
  # --dump-params > FILE, then --params FILE: the same parameters (both presets, one field changed)
  foreach(cmd "detect;lines" "eval;lines" "detect;leaf" "eval;leaf")
    string(REPLACE ";" "_" name "${cmd}")
    if(cmd MATCHES "lines")
      set(field fill_ratio_min)
      set(value 0.55)
    else()
      set(field confidence_threshold)
      set(value 0.7)
    endif()
    add_test(NAME cli_dump_params_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};${cmd}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/dump_params_${name}
                     -DFIELD_KEY=${field} -DFIELD_VALUE=${value} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/params_roundtrip.cmake)
  endforeach()
  # a file of another kind is refused by its schema; a file without one is read
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/leaf_params_for_lines.json
       "{\"schema\": \"doorgeom.door_leaf_params.v1\", \"fill_ratio_min\": 0.5}\n")
  add_test(NAME cli_params_wrong_schema
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;lines;--dump-params;--params;${CMAKE_CURRENT_BINARY_DIR}/leaf_params_for_lines.json"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=schema doorgeom.door_leaf_params.v1, expected doorgeom.line_door_params.v1" -P ${expect})
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/leaf_params_no_schema.json "{\"up\": [0, 0, 1], \"sensor_height\": null}\n")
  add_test(NAME cli_params_no_schema
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;leaf;--dump-params;--params;${CMAKE_CURRENT_BINARY_DIR}/leaf_params_no_schema.json"
                   -DEXPECT_STATUS=0 "-DEXPECT_STDOUT=\"up\": \\[\n? *0,\n? *0,\n? *1\n? *\\].*\"sensor_height\": null" -P ${expect})
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/leaf_params_bad_type.json "{\"measures.door_width\": {\"ideals\": []}}\n")
  add_test(NAME cli_params_bad_measure
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;leaf;--dump-params;--params;${CMAKE_CURRENT_BINARY_DIR}/leaf_params_bad_type.json"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=measures.door_width.ideals must be an array of 1 to 6 numbers" -P ${expect})
  # the printed Delta of §3.6 (line_door_params::delta) is read by name
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/lines_params_printed.json "{\"preset\": \"paper\", \"delta\": \"printed\"}\n")
  add_test(NAME cli_params_delta_printed
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;lines;--dump-params;--params;${CMAKE_CURRENT_BINARY_DIR}/lines_params_printed.json"
                   -DEXPECT_STATUS=0 "-DEXPECT_STDOUT=\"delta\": \"printed\"" -P ${expect})
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/lines_params_bad_delta.json "{\"delta\": \"max\"}\n")
  add_test(NAME cli_params_delta_bad
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;lines;--dump-params;--params;${CMAKE_CURRENT_BINARY_DIR}/lines_params_bad_delta.json"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=delta must be \"complement\" or \"printed\"" -P ${expect})
  add_test(NAME cli_params_preset_conflict
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;leaf;--dump-params;--preset;paper;--params;${CMAKE_CURRENT_BINARY_DIR}/leaf_params_no_schema.json"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=disagree" -P ${expect})
  add_test(NAME cli_state_wrong_schema
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};state;${CMAKE_CURRENT_BINARY_DIR}/leaf_params_for_lines.json;${CMAKE_CURRENT_SOURCE_DIR}/data/demonstration/000010_depth.png;--camera;${CMAKE_CURRENT_SOURCE_DIR}/data/demonstration/camera.json"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=expected doorgeom.part_model.v1" -P ${expect})
  add_test(NAME cli_detect_leaf_bad_up
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;leaf;x.pcd;--up;0,0" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=--up must be three numbers X,Y,Z" -P ${expect})
  add_test(NAME cli_detect_leaf_zero_up
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};detect;leaf;x.pcd;--up;0,0,0" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=not all zero" -P ${expect})
  # eval commands check their inputs: a set of another preset, a set without clouds
  set(leaf_wrong_ds ${CMAKE_CURRENT_BINARY_DIR}/eval_leaf_wrong_preset)
  add_test(NAME cli_eval_leaf_wrong_preset_dataset
           COMMAND doorgeom_synth --preset corridor_door_views --count 1 --seed 1 --pcd none --out ${leaf_wrong_ds})
  set_tests_properties(cli_eval_leaf_wrong_preset_dataset PROPERTIES FIXTURES_SETUP eval_leaf_wrong_ds)
  add_test(NAME cli_eval_leaf_wrong_preset
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};eval;leaf;${leaf_wrong_ds}" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=preset 'corridor_door_views'; eval leaf scores door_leaf_3d sets" -P ${expect})
  set_tests_properties(cli_eval_leaf_wrong_preset PROPERTIES FIXTURES_REQUIRED eval_leaf_wrong_ds)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eval_leaf_empty)
  add_test(NAME cli_eval_leaf_no_clouds
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};eval;leaf;${CMAKE_CURRENT_BINARY_DIR}/eval_leaf_empty" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=no .pcd files" -P ${expect})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eval_leaf_missing)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/eval_leaf_missing/index.csv "file,label,distance,angle\nnone.pcd,1,1.0,0\n")
  add_test(NAME cli_eval_leaf_missing_file
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};eval;leaf;${CMAKE_CURRENT_BINARY_DIR}/eval_leaf_missing" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=none.pcd: no such file \\(listed in" -P ${expect})
  add_test(NAME cli_eval_lines_progress COMMAND doorgeom_cli eval lines ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_dataset --progress)
  set_tests_properties(cli_eval_lines_progress PROPERTIES FIXTURES_REQUIRED eval_lines_ds
                       PASS_REGULAR_EXPRESSION "doorgeom eval lines: 1 / 4 frames\n.*doorgeom eval lines: 4 / 4 frames\n")
  add_test(NAME cli_eval_lines_wrong_preset
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};eval;lines;${CMAKE_CURRENT_BINARY_DIR}/eval_rgbd_dataset" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=preset 'open_doors_rgbd'; eval lines scores corridor_lines sets" -P ${expect})
  set_tests_properties(cli_eval_lines_wrong_preset PROPERTIES FIXTURES_REQUIRED eval_rgbd_ds)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_missing_frame)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_missing_frame/dataset.json
       "{\"schema\": \"doorgeom-synth-dataset/1\", \"preset\": \"corridor_lines\", \"count\": 1, \"frames\": [\"000000\"]}\n")
  add_test(NAME cli_eval_lines_missing_frame
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};eval;lines;${CMAKE_CURRENT_BINARY_DIR}/eval_lines_missing_frame" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=000000_rgb.png" -P ${expect})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_bad_count)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/eval_lines_bad_count/dataset.json
       "{\"schema\": \"doorgeom-synth-dataset/1\", \"preset\": \"corridor_lines\", \"count\": 3, \"frames\": [\"000000\"]}\n")
  add_test(NAME cli_eval_lines_bad_count
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cli};eval;lines;${CMAKE_CURRENT_BINARY_DIR}/eval_lines_bad_count" -DEXPECT_STATUS=2
                   "-DEXPECT_STDERR=count 3 but 1 frames listed" -P ${expect})
  # a door_leaf_3d cloud, and the same cloud turned into a z-up body frame: --up 0,0,1 finds the
  # same door (examples/tests/leaf_up.py)
  if(Python3_Interpreter_FOUND)
    set(leaf_up_ds ${CMAKE_CURRENT_BINARY_DIR}/leaf_up_dataset)
    add_test(NAME cli_leaf_up_dataset
             COMMAND doorgeom_synth --preset door_leaf_3d --count 1 --start 8 --seed 1 --pcd ascii --out ${leaf_up_ds})
    set_tests_properties(cli_leaf_up_dataset PROPERTIES FIXTURES_SETUP leaf_up_ds)
    add_test(NAME cli_detect_leaf_up
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/leaf_up.py $<TARGET_FILE:doorgeom_cli>
                     ${leaf_up_ds}/000008_cloud.pcd ${CMAKE_CURRENT_BINARY_DIR}/leaf_up)
    set_tests_properties(cli_detect_leaf_up PROPERTIES FIXTURES_REQUIRED leaf_up_ds PASS_REGULAR_EXPRESSION "PASS leaf_up")
  endif()
endif()
# --- end command line ---

# --- C++ examples (examples/cpp): one small program per detector, as the README shows them ---
# Built with the tools and run by CTest, so the README's calls cannot drift from the library.
foreach(example line_doors door_leaf rgbd hallway articulation)
  add_executable(example_${example} cpp/${example}.cpp)
  target_link_libraries(example_${example} PRIVATE doorgeom::doorgeom doorgeom::synth doorgeom_project_options)
endforeach()
target_link_libraries(example_line_doors PRIVATE doorgeom_tool_io)
if(DOORGEOM_BUILD_TESTS)
  add_test(NAME example_line_doors COMMAND example_line_doors ${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png)
  set_tests_properties(example_line_doors PROPERTIES PASS_REGULAR_EXPRESSION "door: confidence .*\n[1-9] door\\(s\\) in 640x320")
  add_test(NAME example_door_leaf COMMAND example_door_leaf)
  set_tests_properties(example_door_leaf PROPERTIES PASS_REGULAR_EXPRESSION "door leaf: confidence 0\\.[89][0-9], 0\\.9[0-9] x 0\\.8[0-9] m, handle yes\n1 door leaf\\(s\\) in 307200 points")
  add_test(NAME example_rgbd COMMAND example_rgbd)
  set_tests_properties(example_rgbd PROPERTIES PASS_REGULAR_EXPRESSION "door: score .*[1-9] door\\(s\\)")
  add_test(NAME example_hallway COMMAND example_hallway)
  set_tests_properties(example_hallway PROPERTIES PASS_REGULAR_EXPRESSION "doorway: .*\n1 doorway\\(s\\) in 12 frames")
  add_test(NAME example_articulation COMMAND example_articulation)
  set_tests_properties(example_articulation PROPERTIES PASS_REGULAR_EXPRESSION "joint: revolute, rms 0\\.0000 m, radius 0\\.350 m")
  add_test(NAME example_articulation_track COMMAND example_articulation ${CMAKE_CURRENT_SOURCE_DIR}/data/track_door_arc.log)
  set_tests_properties(example_articulation_track PROPERTIES PASS_REGULAR_EXPRESSION "joint: revolute, .*radius 0\\.35")
endif()
# --- end C++ examples ---

# --- eval segments / eval boxes (real, hand-labelled photographs) ---
if(DOORGEOM_BUILD_TESTS)
  set(expect ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect_exit.cmake)
  add_test(NAME cli_eval_real_known_scores
           COMMAND ${CMAKE_COMMAND} -DDOORGEOM=$<TARGET_FILE:doorgeom_cli>
                   -DIMAGE=${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/eval_real -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/real_eval.cmake)
  set(real_bad ${CMAKE_CURRENT_BINARY_DIR}/eval_real_bad)
  file(MAKE_DIRECTORY ${real_bad}/empty ${real_bad}/unlabelled ${real_bad}/badcsv ${real_bad}/wrongsize)
  foreach(d unlabelled badcsv wrongsize)
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/data/corridor_7_640x320.png ${real_bad}/${d}/a.png COPYONLY)
  endforeach()
  file(WRITE ${real_bad}/badcsv/a_lines.csv "x1,y1,x2,y2\n1,2,3,4\n1,2,three,4\n")
  file(WRITE ${real_bad}/wrongsize/a.json "{\"width\": 320, \"height\": 160, \"door\": []}\n")
  foreach(cmd segments boxes)
    add_test(NAME cli_eval_${cmd}_no_images
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;${cmd};${real_bad}/empty"
                     -DEXPECT_STATUS=2 "-DEXPECT_STDERR=no images" -P ${expect})
    add_test(NAME cli_eval_${cmd}_unlabelled
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;${cmd};${real_bad}/unlabelled"
                     -DEXPECT_STATUS=2 "-DEXPECT_STDERR=missing \\(the .* of a.png\\)" -P ${expect})
  endforeach()
  add_test(NAME cli_eval_segments_bad_row
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;segments;${real_bad}/badcsv"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=a_lines.csv:3: expected x1,y1,x2,y2" -P ${expect})
  add_test(NAME cli_eval_boxes_wrong_size
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;boxes;${real_bad}/wrongsize"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=labels for an image of width 320, the image has 640" -P ${expect})
  add_test(NAME cli_eval_boxes_bad_subset
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:doorgeom_cli>;eval;boxes;${real_bad}/wrongsize;--subset;half"
                   -DEXPECT_STATUS=2 "-DEXPECT_STDERR=--subset must be all, even or odd" -P ${expect})
  # The optional real-data figures, only where ../shared/data is present.
  foreach(set york-urban-train mcindoor-doors-dev)
    if(IS_DIRECTORY ${DOORGEOM_SHARED_DATA_DIR}/${set})
      if(set STREQUAL york-urban-train)
        add_test(NAME cli_eval_segments_york COMMAND doorgeom_cli eval segments ${DOORGEOM_SHARED_DATA_DIR}/${set})
        set_tests_properties(cli_eval_segments_york PROPERTIES PASS_REGULAR_EXPRESSION "51 images.*\n.*\nlength-weighted recall 0\\.[67]")
      else()
        add_test(NAME cli_eval_boxes_mcindoor COMMAND doorgeom_cli eval boxes ${DOORGEOM_SHARED_DATA_DIR}/${set})
        set_tests_properties(cli_eval_boxes_mcindoor PROPERTIES PASS_REGULAR_EXPRESSION "27 images.*\nTP [0-9]+ ")
      endif()
    endif()
  endforeach()
endif()
# --- end eval segments / eval boxes ---

# --- detect leaf --overlay ---
if(DOORGEOM_BUILD_TESTS AND DOORGEOM_SYNTH_SOURCES)
  set(leaf_overlay_ds ${CMAKE_CURRENT_BINARY_DIR}/leaf_overlay_dataset)
  add_test(NAME cli_detect_leaf_overlay_dataset
           COMMAND doorgeom_synth --preset door_leaf_3d --count 1 --seed 1 --out ${leaf_overlay_ds})
  set_tests_properties(cli_detect_leaf_overlay_dataset PROPERTIES FIXTURES_SETUP leaf_overlay_ds)
  add_test(NAME cli_detect_leaf_overlay
           COMMAND ${CMAKE_COMMAND} -DDOORGEOM=$<TARGET_FILE:doorgeom_cli>
                   -DCLOUD=${leaf_overlay_ds}/000000_cloud.pcd -DWORK=${CMAKE_CURRENT_BINARY_DIR}/leaf_overlay
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/leaf_overlay.cmake)
  set_tests_properties(cli_detect_leaf_overlay PROPERTIES FIXTURES_REQUIRED leaf_overlay_ds)
endif()
# --- end detect leaf --overlay ---
