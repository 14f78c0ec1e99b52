# VTK-style C++ tests: each TestName.cxx defines int TestName(int, char*[]);
# create_test_sourcelist gathers them into one driver, run as
#   DeformCastCxxTests TestName [-V baseline.png] -T output_dir
# Render tests compare with Data/Baseline/TestName.png through
# vtkRegressionTestImage and VTK's default threshold.

set(unit_tests
  TestBSplineBounds.cxx
  TestBSplineTransform.cxx
  TestDeformationContourness.cxx
  TestDeformationIO.cxx
  TestDeformationIOLyingHeaders.cxx
  TestDeformationIOMetaImageForms.cxx
  TestDeformationMeasuresBadInput.cxx
  TestDeformationMeasuresCentralDifferences.cxx
  TestDeformationMeasuresGaussian.cxx
  TestDeformationMeasuresGeometry.cxx
  TestDeformationMeasuresInvariants.cxx
  TestDeformationMeasuresMathAgreement.cxx
  TestDeformationMeasuresNonFinite.cxx
  TestDeformationMeasuresPieces.cxx
  TestDeformationMeasuresPipeline.cxx
  TestDeformationMeasuresPrecision.cxx
  TestDeformationMeasuresThinVolumes.cxx
  TestDeformationMessageCapture.cxx
  TestDeformationNIfTIConventions.cxx
  TestDeformationStatistics.cxx
  TestFieldTransform.cxx
  TestHalfFloat.cxx
  TestInterpolateDisplacement.cxx
  TestShaderLibrary.cxx
  TestShaderVariants.cxx
  TestSkipGrid.cxx
  TestSyntheticDeformationSource.cxx
  TestTransformReaderElastix.cxx
  TestTransformReaderItk.cxx)

set(render_tests
  TestDeformationMapperBadInput.cxx
  TestDeformationMapperCoverage.cxx
  TestDeformationMapperGrids.cxx
  TestDeformationMapperGPUMemory.cxx
  TestDeformationMapperLargeVolumes.cxx
  TestDeformationMapperResources.cxx
  TestDeformationMapperUpdates.cxx
  TestFocusGrowthFig2.cxx
  TestFocusKneeFig3a.cxx
  TestFocusMagnitudeFig2.cxx
  TestContextFig4.cxx
  TestContextInterestProbe.cxx
  TestContextMorph.cxx
  TestContextOverlay.cxx
  TestContextSmear.cxx
  TestFieldTransformRendering.cxx
  TestFocusWithGeometry.cxx
  TestFoldCriterionCheckerboard.cxx
  TestFoldBehindShell.cxx
  TestGrowthStorage.cxx
  TestScalarGradientStorage.cxx
  TestSkippingAgreement.cxx
  TestStaticContextFig3b.cxx
  TestStripesFig6Angle.cxx
  TestStripesFig6Magnitude.cxx
  TestStripesFig6None.cxx
  TestStripesFig6Stripes.cxx
  TestStripesOrientation.cxx
  TestLightingFollowsLight.cxx
  TestPerspectiveEyePosition.cxx
  TestRaycasterInterface.cxx
  TestSliceViewFig2.cxx
  TestSliceViewFolds.cxx
  TestSliceViewKnee.cxx
  TestSliceViewLines.cxx)

# Tests with arguments of their own.
set(harness_tests
  TestFuzzCorpus.cxx
  TestSliceViewGeometry.cxx
  TestTransformsAgainstAnts.cxx
  TestTransformsAgainstElastix.cxx
  TestTransformsAgainstItk.cxx
  TestTransformsAgainstNiftyReg.cxx
  TestDeformationNIfTIThroughITK.cxx
  TestGLSLAgreement.cxx
  TestGLSLBSplineChain.cxx
  TestGLSLContourness.cxx
  TestGLSLStress.cxx
  TestGLSLSurfaces.cxx)

create_test_sourcelist(test_sources DeformCastCxxTests.cxx
  ${unit_tests} ${render_tests} ${harness_tests})
add_executable(DeformCastCxxTests ${test_sources})
target_include_directories(DeformCastCxxTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(DeformCastCxxTests PRIVATE
  DeformCast::DeformCast
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
  VTK::FiltersGeneral VTK::FiltersSources VTK::IOCore VTK::IOImage VTK::IOXML VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::TestingRendering VTK::InteractionStyle VTK::zlib
  VTK::RenderingFreeType VTK::hdf5)
vtk_module_autoinit(TARGETS DeformCastCxxTests MODULES
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)

foreach (test_file IN LISTS unit_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  add_test(NAME ${test_name}
    COMMAND DeformCastCxxTests ${test_name} -T "${deformcast_test_output_dir}")
  set_tests_properties(${test_name} PROPERTIES LABELS "unit")
endforeach ()

# Its NIfTI files serve the command-line tests of the conventions.
set_tests_properties(TestDeformationNIfTIConventions PROPERTIES FIXTURES_SETUP nifti_conventions)
# Their transform files serve the command-line tests of transforms.
set_tests_properties(TestTransformReaderElastix PROPERTIES FIXTURES_SETUP transform_files_elastix)
set_tests_properties(TestTransformReaderItk PROPERTIES FIXTURES_SETUP transform_files_itk)
# Its lying files serve the command-line tests of bad input.
set_tests_properties(TestDeformationIOLyingHeaders PROPERTIES FIXTURES_SETUP lying_headers)

foreach (test_file IN LISTS render_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  add_test(NAME ${test_name}
    COMMAND DeformCastCxxTests ${test_name}
      -D "${PROJECT_SOURCE_DIR}/Testing/Data"
      -T "${deformcast_test_output_dir}"
      -V "${deformcast_baseline_dir}/${test_name}.png")
  set_tests_properties(${test_name} PROPERTIES LABELS "render")
endforeach ()

# ITK's reading of what DeformCast writes, through Debian's transformix
# (scripts/setup.sh installs elastix).
find_program(DEFORMCAST_TRANSFORMIX transformix)
if (NOT DEFORMCAST_TRANSFORMIX)
  set(DEFORMCAST_TRANSFORMIX "transformix-not-found-run-scripts-setup.sh")
endif ()
add_test(NAME TestDeformationNIfTIThroughITK
  COMMAND DeformCastCxxTests TestDeformationNIfTIThroughITK
    "${DEFORMCAST_TRANSFORMIX}" "${deformcast_test_output_dir}")
set_tests_properties(TestDeformationNIfTIThroughITK PROPERTIES LABELS "unit")

# DeformCast's evaluation of elastix's transforms against transformix's.
find_program(DEFORMCAST_ELASTIX elastix)
if (NOT DEFORMCAST_ELASTIX)
  set(DEFORMCAST_ELASTIX "elastix-not-found-run-scripts-setup.sh")
endif ()
add_test(NAME TestTransformsAgainstElastix
  COMMAND DeformCastCxxTests TestTransformsAgainstElastix
    "${DEFORMCAST_ELASTIX}" "${DEFORMCAST_TRANSFORMIX}" "${deformcast_test_output_dir}")
set_tests_properties(TestTransformsAgainstElastix PROPERTIES LABELS "unit"
  FIXTURES_SETUP elastix_registration)

# DeformCast's reading of an ANTs registration against ANTs' own outputs,
# and against this machine's antsApplyTransforms where ANTs is installed.
find_program(DEFORMCAST_ANTS_APPLY antsApplyTransforms PATHS /usr/lib/ants)
add_test(NAME TestTransformsAgainstAnts
  COMMAND DeformCastCxxTests TestTransformsAgainstAnts
    "${PROJECT_SOURCE_DIR}/Testing/Data/Transforms/ants" "${deformcast_test_output_dir}"
    $<$<BOOL:${DEFORMCAST_ANTS_APPLY}>:${DEFORMCAST_ANTS_APPLY}>)
set_tests_properties(TestTransformsAgainstAnts PROPERTIES LABELS "unit")

# The fuzzers' corpus through the readers: read, or refused in one line.
add_test(NAME TestFuzzCorpus
  COMMAND DeformCastCxxTests TestFuzzCorpus "${PROJECT_SOURCE_DIR}/Testing/Fuzz")
set_tests_properties(TestFuzzCorpus PROPERTIES LABELS "unit")

# DeformCast's reading of NiftyReg's control-point grids against NiftyReg's
# own reg_transform and reg_jacobian.
add_test(NAME TestTransformsAgainstNiftyReg
  COMMAND DeformCastCxxTests TestTransformsAgainstNiftyReg
    "${PROJECT_SOURCE_DIR}/Testing/Data/Transforms/niftyreg")
set_tests_properties(TestTransformsAgainstNiftyReg PROPERTIES LABELS "unit")

# DeformCast's reading of ITK's transform files against ITK's own points,
# the files written by OutsideBuilds/ItkTransforms with this machine's ITK.
add_test(NAME TestTransformsAgainstItk
  COMMAND DeformCastCxxTests TestTransformsAgainstItk "${deformcast_itk_transforms_dir}")
set_tests_properties(TestTransformsAgainstItk PROPERTIES LABELS "slow"
  FIXTURES_REQUIRED itk_transform_reference)

# The warped grid against deformcast probe: the tool, and a folder for its field.
add_test(NAME TestSliceViewGeometry
  COMMAND DeformCastCxxTests TestSliceViewGeometry
    "$<TARGET_FILE:deformcast>" "${deformcast_test_output_dir}")
set_tests_properties(TestSliceViewGeometry PROPERTIES LABELS "render")

add_test(NAME TestGLSLAgreement
  COMMAND DeformCastCxxTests TestGLSLAgreement
    "${deformcast_glsl_harness}" "${deformcast_growth_kernel}" "${deformcast_test_output_dir}")
set_tests_properties(TestGLSLAgreement PROPERTIES LABELS "shader")

add_test(NAME TestGLSLStress
  COMMAND DeformCastCxxTests TestGLSLStress
    "${deformcast_glsl_harness}" "${deformcast_growth_kernel}" "${deformcast_test_output_dir}")
set_tests_properties(TestGLSLStress PROPERTIES LABELS "shader")

add_test(NAME TestGLSLContourness
  COMMAND DeformCastCxxTests TestGLSLContourness
    "${deformcast_glsl_harness}" "${deformcast_contourness_interface}"
    "${deformcast_contourness_kernel}" "${deformcast_test_output_dir}")
set_tests_properties(TestGLSLContourness PROPERTIES LABELS "shader")
# The same through EGL, where the first harness is OSMesa (Testing/GLSL).
if (deformcast_glsl_harness_egl)
  add_test(NAME TestGLSLContourness.EGL
    COMMAND DeformCastCxxTests TestGLSLContourness
      "${deformcast_glsl_harness_egl}" "${deformcast_contourness_interface}"
      "${deformcast_contourness_kernel}" "${deformcast_test_output_dir}/egl")
  set_tests_properties(TestGLSLContourness.EGL PROPERTIES LABELS "shader")
  file(MAKE_DIRECTORY "${deformcast_test_output_dir}/egl")
endif ()
add_test(NAME TestGLSLBSplineChain
  COMMAND DeformCastCxxTests TestGLSLBSplineChain
    "${deformcast_glsl_harness}" "${deformcast_bspline_kernel}" "${deformcast_test_output_dir}")
set_tests_properties(TestGLSLBSplineChain PROPERTIES LABELS "shader")
add_test(NAME TestGLSLSurfaces
  COMMAND DeformCastCxxTests TestGLSLSurfaces
    "${deformcast_glsl_harness}" "${deformcast_surface_kernel}" "${deformcast_test_output_dir}")
set_tests_properties(TestGLSLSurfaces PROPERTIES LABELS "shader")

deformcast_finish_test_folder()
