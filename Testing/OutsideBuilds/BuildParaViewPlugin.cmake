# cmake -P script: configure and build SOURCE (Plugin/) in BUILD against
# the installed ParaView, with python3-paraview unpacked in
# PARAVIEW_PYTHON_ROOT where it could not be installed.
include("${CMAKE_CURRENT_LIST_DIR}/RunStep.cmake")

run_step("${CMAKE_COMMAND}" -S "${SOURCE}" -B "${BUILD}" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release
  "-DDEFORMCAST_PARAVIEW_PYTHON_ROOT=${PARAVIEW_PYTHON_ROOT}")
run_step("${CMAKE_COMMAND}" --build "${BUILD}")
