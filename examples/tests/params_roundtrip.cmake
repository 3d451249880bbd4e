# SPDX-License-Identifier: BSD-3-Clause
# `--dump-params` round trip of a detect or eval command (CMD, a ;-list, e.g. doorgeom;detect;lines):
# for each preset, the dump (with its "schema") written to a file and read back with --params
# dumps the same text; the two presets' dumps differ; a dump with one field changed reads back
# with that field changed. WORK is a scratch directory, FIELD a "key": value pair to change.
file(MAKE_DIRECTORY ${WORK})
foreach(preset improved paper)
  execute_process(COMMAND ${CMD} --dump-params --preset ${preset} RESULT_VARIABLE status
                  OUTPUT_VARIABLE first ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "--dump-params --preset ${preset}: exit ${status}: ${err}")
  endif()
  if(NOT first MATCHES "\"schema\": \"doorgeom\\.[a-z_]+_params\\.v1\"" OR
     NOT first MATCHES "\"preset\": \"${preset}\"")
    message(FATAL_ERROR "--dump-params without schema or preset: ${first}")
  endif()
  file(WRITE ${WORK}/${preset}.json "${first}")
  execute_process(COMMAND ${CMD} --dump-params --params ${WORK}/${preset}.json
                  RESULT_VARIABLE status OUTPUT_VARIABLE second ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT first STREQUAL second)
    message(FATAL_ERROR "--params of the dump gives another dump (exit ${status}, ${err}):\n${first}\n---\n${second}")
  endif()
  set(dump_${preset} "${first}")
endforeach()
if(dump_improved STREQUAL dump_paper)
  message(FATAL_ERROR "the improved and paper presets dump the same parameters")
endif()
string(REGEX MATCH "\"${FIELD_KEY}\": [^,\n]+" old "${dump_improved}")
if(old STREQUAL "")
  message(FATAL_ERROR "no ${FIELD_KEY} in the dump")
endif()
string(REPLACE "${old}" "\"${FIELD_KEY}\": ${FIELD_VALUE}" changed "${dump_improved}")
file(WRITE ${WORK}/changed.json "${changed}")
execute_process(COMMAND ${CMD} --dump-params --params ${WORK}/changed.json RESULT_VARIABLE status
                OUTPUT_VARIABLE third ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT third STREQUAL changed)
  message(FATAL_ERROR "a changed field does not read back (exit ${status}, ${err}):\n${changed}\n---\n${third}")
endif()
message(STATUS "round trip of both presets and of ${FIELD_KEY} = ${FIELD_VALUE}")
