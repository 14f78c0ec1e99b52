# cmake -P script: run PARAVIEW (the GUI) with SCRIPT, which marks its end
# in MARK; fail when it did not get there or ParaView reported an error or
# a warning.
file(REMOVE "${MARK}")
set(ENV{DEFORMCAST_GUI_MARK} "${MARK}")
execute_process(COMMAND "${PARAVIEW}" --dr "--script=${SCRIPT}" --exit
  OUTPUT_VARIABLE output ERROR_VARIABLE output RESULT_VARIABLE result)
message("${output}")
if (NOT result EQUAL 0)
  message(FATAL_ERROR "paraview failed (${result})")
endif ()
if (output MATCHES "ERR\\||WARN\\||Traceback")
  message(FATAL_ERROR "paraview reported errors or warnings (above)")
endif ()
if (NOT EXISTS "${MARK}")
  message(FATAL_ERROR "the script did not run to its end")
endif ()
file(READ "${MARK}" mark)
message("${mark}")
if (NOT mark MATCHES "^'Deformation Volume' Smear")
  message(FATAL_ERROR "the display is not a Deformation Volume with its properties")
endif ()
