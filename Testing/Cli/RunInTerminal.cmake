# cmake -P script: runs TOOL with ARGS ("|"-separated) on a pseudo-terminal
# (util-linux's script), as a user at a terminal would, and checks that what
# the terminal shows matches the regular expression SHOWS. Where the machine
# gives no pseudo-terminal (the matrix's chroots mount no devpts), it says
# so and ctest counts the test skipped (SKIP_REGULAR_EXPRESSION).
cmake_minimum_required(VERSION 3.16)
string(REPLACE "|" ";" arguments "${ARGS}")
set(command "'${TOOL}'")
foreach (argument IN LISTS arguments)
  string(APPEND command " '${argument}'")
endforeach ()
execute_process(
  COMMAND script -qec "${command}" /dev/null
  RESULT_VARIABLE status
  OUTPUT_VARIABLE shown
  ERROR_VARIABLE shown
  TIMEOUT 120)
if (NOT status EQUAL 0 AND shown MATCHES "failed to create pseudo-terminal")
  message(STATUS "skipped: no pseudo-terminal on this machine (${shown})")
  return()
elseif (NOT status EQUAL 0)
  message(FATAL_ERROR "${command}\nexit ${status}\n${shown}")
endif ()
if (NOT shown MATCHES "${SHOWS}")
  message(FATAL_ERROR "the terminal does not show '${SHOWS}'\n${command}\n${shown}")
endif ()
