# SPDX-License-Identifier: BSD-3-Clause
# Checks that FILE exists and its text matches the regular expression PATTERN.
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${FILE} was not written")
endif()
file(READ "${FILE}" text)
if(NOT text MATCHES "${PATTERN}")
  message(FATAL_ERROR "${FILE} does not match '${PATTERN}'")
endif()
message(STATUS "${FILE} matches")
