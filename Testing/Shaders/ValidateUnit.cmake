# cmake -P script: write the translation unit for SHADER (plus the optional
# EXTRA snippet) with UNIT_TOOL, validate it with VALIDATOR, and require the
# outcome EXPECT (pass or fail).
set(tool_arguments "${SHADER}")
if (EXTRA)
  list(APPEND tool_arguments --extra "${EXTRA}")
endif ()
execute_process(
  COMMAND "${UNIT_TOOL}" --interface "${INTERFACE}" ${tool_arguments}
  OUTPUT_FILE "${UNIT}"
  ERROR_VARIABLE tool_error
  RESULT_VARIABLE tool_result)
if (NOT tool_result EQUAL 0)
  message(FATAL_ERROR "could not compose ${SHADER}: ${tool_error}")
endif ()

execute_process(
  COMMAND "${VALIDATOR}" -S frag "${UNIT}"
  OUTPUT_VARIABLE validator_output
  ERROR_VARIABLE validator_output
  RESULT_VARIABLE validator_result)

if (EXPECT STREQUAL "pass" AND NOT validator_result EQUAL 0)
  message(FATAL_ERROR "glslang rejects ${UNIT}:\n${validator_output}")
elseif (EXPECT STREQUAL "fail")
  if (validator_result EQUAL 0)
    message(FATAL_ERROR "glslang accepted the broken unit ${UNIT}")
  endif ()
  if (NOT validator_output MATCHES "ERROR: ")
    message(FATAL_ERROR "glslang failed without a compile error:\n${validator_output}")
  endif ()
  message(STATUS "rejected as expected:\n${validator_output}")
endif ()
