# cmake -P script: install BUILD_DIR into PREFIX, build CONSUMER_SOURCE
# against it in CONSUMER_BUILD and run the program it makes.
include("${CMAKE_CURRENT_LIST_DIR}/RunStep.cmake")

file(REMOVE_RECURSE "${PREFIX}" "${CONSUMER_BUILD}")
run_step("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}")
run_step("${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE}" -B "${CONSUMER_BUILD}" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${PREFIX}" -DCMAKE_BUILD_TYPE=Release)
run_step("${CMAKE_COMMAND}" --build "${CONSUMER_BUILD}")
run_step("${CONSUMER_BUILD}/EmbedMapper" "${CONSUMER_BUILD}/embed.png")
if (NOT EXISTS "${CONSUMER_BUILD}/embed.png")
  message(FATAL_ERROR "EmbedMapper wrote no image")
endif ()
