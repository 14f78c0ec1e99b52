# cmake -P script: runs TOOL with ARGS ("|"-separated) and holds it to the
# command-line contract of SPEC:
#   EXIT       the exit status it must return (0 or 2)
#   STDERR     a regular expression stderr must match; with EXIT 2 stderr
#              must also be exactly one line
#   STDOUT     a regular expression stdout must match
#   OUTPUT     a file it must write (removed first, so a stale one fails)
#   CONTAINS   "|"-separated strings the text lines in the first 64 KiB of
#              OUTPUT must hold (the XML or MetaImage header)
#   MAKE_FILE  a file to create first with the text MAKE_CONTENT (bad input)
cmake_minimum_required(VERSION 3.16)
string(REPLACE "|" ";" arguments "${ARGS}")
if (MAKE_FILE)
  file(WRITE "${MAKE_FILE}" "${MAKE_CONTENT}")
endif ()
if (OUTPUT)
  file(REMOVE "${OUTPUT}")
endif ()

execute_process(
  COMMAND "${TOOL}" ${arguments}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE standard_output
  ERROR_VARIABLE standard_error
  TIMEOUT 120)
set(report "deformcast ${arguments}\nexit: ${status}\nstdout: ${standard_output}\nstderr: ${standard_error}")

if (NOT "${status}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "expected exit status ${EXIT}\n${report}")
endif ()
if ("${EXIT}" STREQUAL "2")
  string(REGEX MATCHALL "\n" line_ends "${standard_error}")
  list(LENGTH line_ends lines)
  if (NOT lines EQUAL 1 OR NOT standard_error MATCHES "\n$")
    message(FATAL_ERROR "expected exactly one line on stderr\n${report}")
  endif ()
endif ()
if (DEFINED STDERR AND NOT standard_error MATCHES "${STDERR}")
  message(FATAL_ERROR "stderr does not match '${STDERR}'\n${report}")
endif ()
if (DEFINED STDOUT AND NOT standard_output MATCHES "${STDOUT}")
  message(FATAL_ERROR "stdout does not match '${STDOUT}'\n${report}")
endif ()
if (OUTPUT)
  if (NOT EXISTS "${OUTPUT}")
    message(FATAL_ERROR "no output file ${OUTPUT}\n${report}")
  endif ()
  file(STRINGS "${OUTPUT}" head LIMIT_INPUT 65536)
  string(REPLACE "|" ";" expected_strings "${CONTAINS}")
  foreach (expected IN LISTS expected_strings)
    string(FIND "${head}" "${expected}" position)
    if (position LESS 0)
      message(FATAL_ERROR "${OUTPUT} does not hold '${expected}'\n${report}")
    endif ()
  endforeach ()
endif ()
