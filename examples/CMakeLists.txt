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
