# Test groups, selectable with ctest -L:
#   unit    CPU-only checks of filters, math and the command line
#   render  images through VTK's ray caster on Mesa llvmpipe (needs X: the
#           test command runs ctest under xvfb-run)
#   shader  glslang validation of Shaders/ and of every composed variant, and
#           the OSMesa GLSL harness
#   slow    builds outside this tree (install consumer, ParaView's VTK)
# The README's test command runs them all.

set(deformcast_baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(deformcast_test_output_dir "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${deformcast_test_output_dir}")

add_subdirectory(GLSL)
add_subdirectory(Cxx)
add_subdirectory(Cli)
add_subdirectory(Shaders)
add_subdirectory(OutsideBuilds)
add_subdirectory(Benchmarks)
