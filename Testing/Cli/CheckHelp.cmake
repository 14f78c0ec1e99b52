# cmake -P script: `TOOL COMMAND --help` exits 0 and every option line
# ("  --name ...") says its default, or that it is required.
cmake_minimum_required(VERSION 3.16)
execute_process(
  COMMAND "${TOOL}" ${COMMAND} --help
  RESULT_VARIABLE status
  OUTPUT_VARIABLE help
  TIMEOUT 30)
if (NOT status EQUAL 0)
  message(FATAL_ERROR "deformcast ${COMMAND} --help exited ${status}\n${help}")
endif ()
# Semicolons in the help would split its lines as a CMake list.
string(REPLACE ";" "," help "${help}")
string(REPLACE "\n" ";" lines "${help}")
set(options 0)
foreach (line IN LISTS lines)
  if (line MATCHES "^  -")
    math(EXPR options "${options} + 1")
    if (NOT line MATCHES "default|required|show this help")
      message(FATAL_ERROR "deformcast ${COMMAND} --help: no default in\n${line}")
    endif ()
  endif ()
endforeach ()
if (options LESS 3)
  message(FATAL_ERROR "deformcast ${COMMAND} --help lists ${options} options\n${help}")
endif ()
