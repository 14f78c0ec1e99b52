# cmake -P script: DUMPER writes every composed variant of shard SHARD of
# SHARDS into OUTPUT_DIR; each must pass VALIDATOR, and there must be as many
# as DUMPER enumerated.
file(REMOVE_RECURSE "${OUTPUT_DIR}")
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
execute_process(COMMAND "${DUMPER}" "${OUTPUT_DIR}" ${SHARD} ${SHARDS}
  OUTPUT_VARIABLE dump_output ERROR_VARIABLE dump_error RESULT_VARIABLE dump_result)
if (NOT dump_result EQUAL 0)
  message(FATAL_ERROR "could not dump the variants:\n${dump_output}${dump_error}")
endif ()
string(REGEX MATCH "^[0-9]+" expected "${dump_output}")

file(GLOB units "${OUTPUT_DIR}/*.frag")
list(LENGTH units count)
if (NOT count EQUAL expected OR count EQUAL 0)
  message(FATAL_ERROR "expected ${expected} variants, found ${count}")
endif ()
set(failures "")
foreach (unit IN LISTS units)
  execute_process(COMMAND "${VALIDATOR}" -S frag "${unit}"
    OUTPUT_VARIABLE output ERROR_VARIABLE output RESULT_VARIABLE result)
  if (NOT result EQUAL 0)
    string(APPEND failures "${unit}:\n${output}\n")
  endif ()
endforeach ()
if (failures)
  message(FATAL_ERROR "glslang rejects composed variants:\n${failures}")
endif ()
message(STATUS "${count} composed variants pass glslang")
