# Test groups, selectable with ctest -L:
#   unit    CPU-only checks of filters, math and the command line
#   render  images through VTK's ray caster on Mesa llvmpipe (through X,
#           which the test command's xvfb-run gives, or, where VTK has EGL,
#           without a display)
#   shader  glslang validation of Shaders/ and of every composed variant, and
#           the headless GLSL harness (OSMesa or EGL)
#   slow    builds outside this tree (install consumer, the ParaView plugin),
#           the plugin's pvbatch tests, MPI included, and the brain example's
#           registration (Examples/brain)
#   sanitized  every test of a DEFORMCAST_SANITIZE build (scripts/sanitize.sh)
#   x11     tests that need an X display whatever VTK can do (ParaView's GUI)
# The README's test command runs them all.

set(deformcast_baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(deformcast_test_output_dir "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${deformcast_test_output_dir}")

# Where VTK renders without an X display (vtkDeformationHeadlessRendering
# decides by the same flag: a VTK built with EGL, as Debian forky's 9.6),
# every test but those labelled x11 (ParaView's Qt GUI) runs with no display
# at all, on EGL, so that the suite shows nothing else needs one there; the
# test command's Xvfb then serves the x11 tests alone. Elsewhere every test
# has Xvfb's display.
include(CheckCXXSymbolExists)
set(CMAKE_REQUIRED_LIBRARIES VTK::RenderingOpenGL2)
check_cxx_symbol_exists(VTK_OPENGL_HAS_EGL vtkRenderingOpenGLConfigure.h
  deformcast_renders_without_display)
unset(CMAKE_REQUIRED_LIBRARIES)
if (deformcast_renders_without_display)
  message(STATUS "DeformCast's tests run without an X display, but those labelled x11")
endif ()

# Each test folder calls this last. In a DEFORMCAST_SANITIZE build its tests
# carry the label "sanitized" too, unless the folder says NO_SANITIZER (its
# tests run the library in a Python or ParaView that lacks the sanitizers'
# runtime); where VTK renders without a display, they run without one.
function (deformcast_finish_test_folder)
  cmake_parse_arguments(PARSE_ARGV 0 folder "NO_SANITIZER" "" "")
  get_property(folder_tests DIRECTORY PROPERTY TESTS)
  foreach (test IN LISTS folder_tests)
    if (DEFORMCAST_SANITIZE AND NOT folder_NO_SANITIZER)
      set_property(TEST "${test}" APPEND PROPERTY LABELS "sanitized")
    endif ()
    get_property(labels TEST "${test}" PROPERTY LABELS)
    if (deformcast_renders_without_display AND NOT "x11" IN_LIST labels)
      set_property(TEST "${test}" APPEND PROPERTY ENVIRONMENT_MODIFICATION
        "DISPLAY=unset:" "VTK_DEFAULT_OPENGL_WINDOW=set:vtkEGLRenderWindow")
    endif ()
  endforeach ()
endfunction ()

# The ParaView plugin's build (OutsideBuilds/) and its tests (ParaView/), for
# the ParaView installed: its version names the plugin's folder, and
# python3-paraview is unpacked or installed by scripts/setup.sh.
set(deformcast_paraview_build "${CMAKE_CURRENT_BINARY_DIR}/OutsideBuilds/paraview")
include("${PROJECT_SOURCE_DIR}/Plugin/DeformCastParaViewLocation.cmake")
# Where OutsideBuilds/ItkTransforms writes ITK's transform files and points.
set(deformcast_itk_transforms_dir "${deformcast_test_output_dir}/itk-transforms")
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

