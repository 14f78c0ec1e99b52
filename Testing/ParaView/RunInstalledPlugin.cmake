# cmake -P script: install the plugin's build BUILD into PREFIX, then run
# PVBATCH SCRIPT with PV_PLUGIN_PATH naming the installed plugin's folder
# (lib/paraview-PARAVIEW_VERSION/plugins/DeformCastPlugin).
include("${CMAKE_CURRENT_LIST_DIR}/../OutsideBuilds/RunStep.cmake")

file(REMOVE_RECURSE "${PREFIX}")
run_step("${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}")
set(ENV{PV_PLUGIN_PATH} "${PREFIX}/lib/paraview-${PARAVIEW_VERSION}/plugins/DeformCastPlugin")
run_step("${PVBATCH}" "${SCRIPT}")
