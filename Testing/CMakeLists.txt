# Test groups, selectable with ctest -L:
#   unit    CPU-only checks of filters, math and the command line
#   render  images through VTK's ray caster on Mesa llvmpipe (needs X: the
#           test command runs ctest under xvfb-run)
#   shader  glslang validation of Shaders/ and of every composed variant, and
#           the OSMesa GLSL harness
#   slow    builds outside this tree (install consumer, the ParaView plugin),
#           the plugin's pvbatch tests, MPI included, and the brain example's
#           registration (Examples/brain)
#   sanitized  every test of a DEFORMCAST_SANITIZE build (scripts/sanitize.sh)
# The README's test command runs them all.

set(deformcast_baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(deformcast_test_output_dir "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${deformcast_test_output_dir}")

# Each test folder calls this last: in a DEFORMCAST_SANITIZE build its tests
# carry the label "sanitized" too.
function (deformcast_label_sanitized_tests)
  if (DEFORMCAST_SANITIZE)
    get_property(folder_tests DIRECTORY PROPERTY TESTS)
    foreach (test IN LISTS folder_tests)
      set_property(TEST "${test}" APPEND PROPERTY LABELS "sanitized")
    endforeach ()
  endif ()
endfunction ()

# The ParaView plugin's build (OutsideBuilds/) and its tests (ParaView/);
# python3-paraview is unpacked there by scripts/setup.sh.
set(deformcast_paraview_build "${CMAKE_CURRENT_BINARY_DIR}/OutsideBuilds/paraview")
set(DEFORMCAST_PARAVIEW_PYTHON_ROOT "/opt/python3-paraview" CACHE PATH
  "Where python3-paraview is unpacked (scripts/setup.sh)")
# Where import deformcast finds the package in the build tree.
if (DEFORMCAST_WRAP_PYTHON)
  vtk_module_python_default_destination(deformcast_python_destination)
  set(deformcast_python_path "${CMAKE_BINARY_DIR}/${deformcast_python_destination}")
endif ()

add_subdirectory(GLSL)
add_subdirectory(Cxx)
add_subdirectory(Cli)
add_subdirectory(Shaders)
add_subdirectory(OutsideBuilds)
add_subdirectory(Benchmarks)
add_subdirectory(ParaView)
if (DEFORMCAST_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()

