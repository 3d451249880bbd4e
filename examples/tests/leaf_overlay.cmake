# SPDX-License-Identifier: BSD-3-Clause
# `doorgeom detect leaf CLOUD --overlay OUT.png --json OUT.json` (DOORGEOM, CLOUD, WORK): the
# picture is a PNG of the cloud's size; for an unorganized cloud (written here) the command
# exits 2 and writes neither file.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${DOORGEOM} detect leaf ${CLOUD} --overlay ${WORK}/leaf.png --json ${WORK}/leaf.json
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT EXISTS ${WORK}/leaf.png OR NOT EXISTS ${WORK}/leaf.json)
  message(FATAL_ERROR "detect leaf --overlay: exit ${status}: ${err}")
endif()
file(READ ${WORK}/leaf.png head LIMIT 24 HEX)
file(READ ${WORK}/leaf.json doc)
string(JSON w GET "${doc}" width)
string(JSON h GET "${doc}" height)
string(SUBSTRING "${head}" 32 16 size)  # IHDR width and height, big-endian
math(EXPR expect_w "${w}" OUTPUT_FORMAT HEXADECIMAL)
math(EXPR expect_h "${h}" OUTPUT_FORMAT HEXADECIMAL)
string(SUBSTRING "${head}" 0 16 sig)
if(NOT sig STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "leaf.png is not a PNG: ${head}")
endif()
string(SUBSTRING "${size}" 0 8 hw)
string(SUBSTRING "${size}" 8 8 hh)
math(EXPR got_w "0x${hw}")
math(EXPR got_h "0x${hh}")
if(NOT got_w EQUAL w OR NOT got_h EQUAL h)
  message(FATAL_ERROR "leaf.png is ${got_w}x${got_h}, the cloud ${w}x${h}")
endif()
file(WRITE ${WORK}/flat.pcd "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n0 0 1\n1 0 1\n0 1 1\n")
execute_process(COMMAND ${DOORGEOM} detect leaf ${WORK}/flat.pcd --overlay ${WORK}/flat.png --json ${WORK}/flat.json
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "--overlay needs an organized cloud" OR EXISTS ${WORK}/flat.png OR EXISTS ${WORK}/flat.json)
  message(FATAL_ERROR "unorganized cloud with --overlay: exit ${status}, ${err}")
endif()
message(STATUS "overlay ${got_w}x${got_h}; an unorganized cloud is refused and writes nothing")
