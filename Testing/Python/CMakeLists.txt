# The deformcast Python package (Wrapping/Python) from Debian's python3 with
# python3-vtk9: the build tree here, the install tree after InstallConsumer.
set(deformcast_python_environment "PYTHONPATH=${deformcast_python_path}")

add_test(NAME PythonImport
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonImport.py")
add_test(NAME PythonNumpyMeasures
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestNumpyMeasures.py"
    "$<TARGET_FILE:deformcast>" "${deformcast_test_output_dir}/PythonNumpyMeasures")
add_test(NAME PythonStatisticsAgainstNumpy
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestStatisticsAgainstNumpy.py")
add_test(NAME PythonStatsCommand
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestStatsCommand.py"
    "$<TARGET_FILE:deformcast>" "${deformcast_test_output_dir}/PythonStatsCommand")
add_test(NAME PythonTransformExample
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTransformExample.py"
    "${PROJECT_SOURCE_DIR}/Examples/Python/transform_measures.py"
    "${deformcast_test_output_dir}/elastix/affine/TransformParameters.1.txt"
    "${deformcast_test_output_dir}/elastix/affine/chain/spatialJacobian.mha")
set_tests_properties(PythonTransformExample PROPERTIES FIXTURES_REQUIRED elastix_registration)
set_tests_properties(PythonImport PythonNumpyMeasures PythonStatisticsAgainstNumpy
  PythonStatsCommand PythonTransformExample PROPERTIES
  LABELS "unit" ENVIRONMENT "${deformcast_python_environment}")

add_test(NAME PythonExample
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonExample.py"
    "${PROJECT_SOURCE_DIR}/Examples/Python/synthetic_scene.py"
    "${deformcast_test_output_dir}/PythonExample.png" "${deformcast_baseline_dir}/PythonExample.png")
add_test(NAME PythonSliceFigure
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonExample.py"
    "${PROJECT_SOURCE_DIR}/Examples/Python/slice_figure.py"
    "${deformcast_test_output_dir}/PythonSliceFigure.png" "${deformcast_baseline_dir}/PythonSliceFigure.png")
add_test(NAME PythonFocusThreshold
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestFocusThreshold.py"
    "$<TARGET_FILE:deformcast>" "${deformcast_test_output_dir}/PythonFocusThreshold")
set_tests_properties(PythonExample PythonSliceFigure PythonFocusThreshold PROPERTIES
  LABELS "render" ENVIRONMENT "${deformcast_python_environment}")

# The install tree alone: InstallConsumer's prefix, nothing of the build.
set(install_prefix "${CMAKE_BINARY_DIR}/Testing/OutsideBuilds/prefix")
add_test(NAME PythonInstallTree
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonImport.py"
    "${install_prefix}/")
set_tests_properties(PythonInstallTree PROPERTIES
  LABELS "slow"
  FIXTURES_REQUIRED deformcast_install_prefix
  ENVIRONMENT "PYTHONPATH=${install_prefix}/${deformcast_python_destination}")

# Not labelled sanitized: Debian's python3 cannot load an extension built
# with AddressSanitizer (its runtime must come first).

deformcast_finish_test_folder(NO_SANITIZER)
