# SPDX-License-Identifier: BSD-3-Clause
# Runs CMD (a ;-list) and checks its exit status is EXPECT_STATUS and, when given, that its stderr
# matches EXPECT_STDERR and is one line (EXPECT_NO_STDERR: is empty) and that its stdout matches
# EXPECT_STDOUT. Used by the doorgeom tool's CTests for failure exits and --help.
execute_process(COMMAND ${CMD} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status STREQUAL "${EXPECT_STATUS}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}': ${err}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}': ${out}")
endif()
if(EXPECT_NO_STDERR AND NOT err STREQUAL "")
  message(FATAL_ERROR "stderr is not empty: ${err}")
endif()
string(STRIP "${err}" err_stripped)
if(err_stripped MATCHES "\n")
  message(FATAL_ERROR "stderr has more than one line: ${err}")
endif()
message(STATUS "exit status ${status} as expected: ${err_stripped}")
