# cmake -P script: build ItkTransforms (SOURCE) against this machine's ITK in
# BUILD, and have it write its transform files and ITK's points into OUTPUT.
include("${CMAKE_CURRENT_LIST_DIR}/RunStep.cmake")

file(REMOVE_RECURSE "${OUTPUT}")
file(MAKE_DIRECTORY "${OUTPUT}")
run_step("${CMAKE_COMMAND}" -S "${SOURCE}" -B "${BUILD}" -G "${GENERATOR}"
  -DCMAKE_BUILD_TYPE=Release)
run_step("${CMAKE_COMMAND}" --build "${BUILD}")
run_step("${BUILD}/ItkTransformReference" "${OUTPUT}")
