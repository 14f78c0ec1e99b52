# --transform, --reference and --nonlinear-only through the command line:
# every command takes a chain, and every refusal the reader promises
# reaches the user as one line that names the file. The values themselves
# are held to the tools' own by TestTransformsAgainstElastix (transformix),
# TestTransformsAgainstItk (ITK) and TestTransformsAgainstAnts (ANTs).
# Included by CMakeLists.txt, whose deformcast_cli_test it uses.
set(registered "${deformcast_test_output_dir}/elastix/affine")
set(chain "${registered}/TransformParameters.1.txt")
set(elastix_files "${deformcast_test_output_dir}/transforms-elastix")
set(itk_files "${deformcast_test_output_dir}/transforms-itk")
set(grid_note "^deformcast: [a-z]+: on the fixed image grid of '${chain}' \\(its Size, Index, Spacing, Origin, Direction\\); --reference IMAGE chooses another grid\n")

deformcast_cli_test(MeasuresTransformChain EXIT 0 REQUIRES elastix_registration
  STDERR "${grid_note}$"
  ARGS measures --transform "${chain}" -o "${cli_dir}/chain-measures.vti"
  OUTPUT "${cli_dir}/chain-measures.vti"
  CONTAINS "WholeExtent=\"0 39 0 35 0 23\"" "Name=\"Displacement\"" "Name=\"Determinant\""
    "Name=\"Growth\"" "Name=\"FoldMask\"")
deformcast_cli_test(MeasuresTransformOnReference EXIT 0 REQUIRES elastix_registration fig2_mhd
  STDERR "^$"
  ARGS measures --transform "${chain}" --reference "${cli_dir}/fig2.mhd" --array Determinant
    -o "${cli_dir}/chain-on-fig2.mha"
  OUTPUT "${cli_dir}/chain-on-fig2.mha" CONTAINS "DimSize = 64 64 64")
deformcast_cli_test(MeasuresTransformDenseRoute EXIT 0 REQUIRES elastix_registration
  ARGS measures --transform "${chain}" --method gaussian --sigma 1 --nonlinear-only
    --array LogDeterminant -o "${cli_dir}/chain-gaussian.nii.gz"
  OUTPUT "${cli_dir}/chain-gaussian.nii.gz")
deformcast_cli_test(ProbeTransformAtPoint EXIT 0 REQUIRES elastix_registration
  STDOUT "voxel: [0-9]+ [0-9]+ [0-9]+ [^\n]*\nu_at_point: [^\n]*\nJ_at_point: [^\n]*\ndet_J_at_point: [0-9.e-]+\nu: [^\n]*\nJ: [^\n]*\ndet_J: "
  ARGS probe --transform "${chain}" --point 0,0,0)
deformcast_cli_test(StatsTransform EXIT 0 REQUIRES elastix_registration
  STDOUT "\"voxels\": 34560,"
  ARGS stats --transform "${chain}")
deformcast_render_test(RenderTransform EXIT 0 REQUIRES elastix_registration
  STDERR "^deformcast: render: '${chain}' sampled once onto a dense field on the fixed image grid of '${chain}' [^\n]*, 40 x 36 x 24 points; the ray caster evaluates its Jacobian exactly at every sample, from the B-spline's coefficients [^\n]*\n$"
  ARGS render --transform "${chain}" --size 64,64 -o "${cli_dir}/chain.png"
  OUTPUT "${cli_dir}/chain.png")
deformcast_render_test(SliceTransform EXIT 0 REQUIRES elastix_registration
  ARGS slice --transform "${chain}" --scalar "${deformcast_test_output_dir}/elastix/fixed.mha"
    --grid 8 --size 96,96 -o "${cli_dir}/chain-slice.png"
  OUTPUT "${cli_dir}/chain-slice.png")

# Bad usage.
deformcast_cli_test(MeasuresFieldAndTransform EXIT 2 REQUIRES fig2_vti elastix_registration
  STDERR "measures: give --field FILE or --transform FILE, not both"
  ARGS measures --field "${cli_dir}/fig2.vti" --transform "${chain}" -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresAnalyticField EXIT 2 REQUIRES fig2_vti
  STDERR "measures: --method analytic needs --transform"
  ARGS measures --field "${cli_dir}/fig2.vti" --method analytic -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresScaleWithAnalytic EXIT 2 REQUIRES elastix_registration
  STDERR "measures: option --scale does not apply to --method analytic"
  ARGS measures --transform "${chain}" --scale 2 -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresReferenceWithoutTransform EXIT 2 REQUIRES fig2_vti
  STDERR "measures: option --reference needs --transform"
  ARGS measures --field "${cli_dir}/fig2.vti" --reference "${cli_dir}/fig2.vti"
    -o "${cli_dir}/none.vti")
deformcast_cli_test(StatsNonlinearOnlyWithoutTransform EXIT 2 REQUIRES fig2_vti
  STDERR "stats: option --nonlinear-only needs --transform"
  ARGS stats --field "${cli_dir}/fig2.vti" --nonlinear-only)
deformcast_cli_test(ProbeBadInverseSyntax EXIT 2
  STDERR "probe: option --transform needs FILE or \\[FILE,1\\] \\(antsApplyTransforms' inverse\\), not '\\[a.mat,2\\]'"
  ARGS probe --transform "[a.mat,2]" --point 0,0,0)
deformcast_cli_test(MeasuresLinearWithoutGrid EXIT 2 REQUIRES transform_files_itk
  STDERR "measures: '[^']*/affine.txt' name no grid to sample on \\(linear transforms alone\\): give --reference IMAGE"
  ARGS measures --transform "${itk_files}/affine.txt" -o "${cli_dir}/none.vti")

# Bad input: the reader's refusals, one line naming the file.
# deformcast_refusal_tests(FIXTURE folder COMMAND command [EXTRA arg...] CASES "file|problem"...)
function (deformcast_refusal_tests fixture folder)
  cmake_parse_arguments(PARSE_ARGV 2 refusal "" "COMMAND" "EXTRA;CASES")
  foreach (case IN LISTS refusal_CASES)
    string(REPLACE "|" ";" case "${case}")
    list(GET case 0 file)
    list(GET case 1 problem)
    string(REGEX REPLACE "[^A-Za-z0-9]" "" name "${file}")
    deformcast_cli_test(TransformRefused${name} EXIT 2 REQUIRES ${fixture}
      STDERR "^deformcast: ${refusal_COMMAND}: '${folder}/${file}': ${problem}"
      ARGS ${refusal_COMMAND} --transform "${folder}/${file}" ${refusal_EXTRA})
  endforeach ()
endfunction ()
deformcast_refusal_tests(transform_files_elastix "${elastix_files}" COMMAND measures
  EXTRA -o "${cli_dir}/none.vti"
  CASES
    "unknown.txt|unknown transform type 'SplineKernelTransform'"
    "orphan.txt|its initial transform file 'gone.txt' does not exist"
    "loop-a.txt|the chain of initial transforms loops:"
    "short.txt|AffineTransform has 11 parameters; it needs 12"
    "nan.txt|TransformParameters's value 2, 'nan', is not a finite number"
    "singular.txt|AffineTransform's matrix is singular"
    "huge.txt|the grid of 100000 x 100000 x 100000 points needs .* of the memory budget")
deformcast_refusal_tests(transform_files_itk "${itk_files}" COMMAND stats
  EXTRA --reference "${itk_files}/warp.vti"
  CASES
    "other.h5|an HDF5 file without /TransformGroup: not a transform file ITK wrote"
    "nine.mat|AffineTransform has 9 parameters; it needs 12"
    "kernel.tfm|unknown transform type 'ThinPlateSplineKernelTransform_double_3_3'")
deformcast_cli_test(TransformRefusedInvertedWarp EXIT 2 REQUIRES transform_files_itk
  STDERR "^deformcast: probe: '${itk_files}/warp.vti': only a linear transform can be inverted"
  ARGS probe --transform "[${itk_files}/warp.vti,1]" --point 0,0,0)

# NiftyReg's control-point grid: a transform, not a field.
set(niftyreg "${PROJECT_SOURCE_DIR}/Testing/Data/Transforms/niftyreg")
deformcast_cli_test(MeasuresNiftyRegGrid EXIT 0
  STDERR "^deformcast: measures: on the B-spline's domain, [0-9]+ x [0-9]+ x [0-9]+ points 1.25 x 1.25 x 1.25 mm apart \\(a quarter of its node spacing\\); --reference IMAGE chooses another grid\n$"
  ARGS measures --transform "${niftyreg}/cpp.nii.gz" --array Determinant -o "${cli_dir}/niftyreg-det.mha"
  OUTPUT "${cli_dir}/niftyreg-det.mha")
deformcast_cli_test(ProbeNiftyRegGridOnReference EXIT 0
  STDOUT "voxel: 16 18 14 "
  ARGS probe --transform "${niftyreg}/cpp.nii.gz" --reference "${niftyreg}/ref.nii.gz"
    --point 12.408,-55.079,7.482)
deformcast_cli_test(MeasuresNiftyRegGridAsField EXIT 2
  STDERR "'${niftyreg}/cpp.nii.gz': a NiftyReg control-point grid \\(NREG_TRANS, intent_p1 2\\), not a displacement field: read it as a transform \\(--transform FILE\\)"
  ARGS measures --field "${niftyreg}/cpp.nii.gz" -o "${cli_dir}/none.vti")
