# End-to-end runs of the deformcast command line (SPEC "Command line"):
# successful runs write their files with the expected arrays; bad usage and
# bad input exit 2 with one line on stderr that names the file.
set(cli_dir "${deformcast_test_output_dir}/cli")
file(MAKE_DIRECTORY "${cli_dir}")

# deformcast_cli_test(NAME EXIT status ARGS arg... [STDERR regex] [STDOUT regex] [OUTPUT file]
#   [CONTAINS string...] [MAKE_FILE file MAKE_CONTENT text] [SETUP fixture]
#   [REQUIRES fixture...])
function (deformcast_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 cli "" "EXIT;STDERR;STDOUT;OUTPUT;MAKE_FILE;MAKE_CONTENT;SETUP"
    "ARGS;CONTAINS;REQUIRES")
  string(REPLACE ";" "|" joined_arguments "${cli_ARGS}")
  string(REPLACE ";" "|" joined_contains "${cli_CONTAINS}")
  set(options "-DTOOL=$<TARGET_FILE:deformcast>" "-DARGS=${joined_arguments}" "-DEXIT=${cli_EXIT}")
  foreach (option STDERR STDOUT OUTPUT MAKE_FILE MAKE_CONTENT)
    if (DEFINED cli_${option})
      list(APPEND options "-D${option}=${cli_${option}}")
    endif ()
  endforeach ()
  add_test(NAME Cli.${name}
    COMMAND "${CMAKE_COMMAND}" ${options} "-DCONTAINS=${joined_contains}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDeformcast.cmake")
  set_tests_properties(Cli.${name} PROPERTIES LABELS "unit")
  if (cli_SETUP)
    set_tests_properties(Cli.${name} PROPERTIES FIXTURES_SETUP ${cli_SETUP})
  endif ()
  if (cli_REQUIRES)
    set_tests_properties(Cli.${name} PROPERTIES FIXTURES_REQUIRED "${cli_REQUIRES}")
  endif ()
endfunction ()

# ---- the version: the VERSION file's, the VTK, and a renderer line either
# way (none without a display).
deformcast_cli_test(Version EXIT 0 ARGS --version
  STDOUT "^deformcast ${PROJECT_VERSION}\nVTK [0-9.]+[^\n]* \\(built against [0-9.]+\\)\nrenderer: ")

# ---- synth
deformcast_cli_test(SynthFig2 EXIT 0 SETUP fig2_vti
  ARGS synth --preset fig2 -o "${cli_dir}/fig2.vti"
  OUTPUT "${cli_dir}/fig2.vti"
  CONTAINS "WholeExtent=\"0 63 0 63 0 63\"" "Name=\"Displacement\"" "Name=\"AnalyticDeterminant\""
    "Name=\"AnalyticGrowth\"")
deformcast_cli_test(SynthFig2Mhd EXIT 0 SETUP fig2_mhd
  ARGS synth --preset fig2 -o "${cli_dir}/fig2.mhd"
  OUTPUT "${cli_dir}/fig2.mhd"
  CONTAINS "DimSize = 64 64 64" "ElementNumberOfChannels = 3" "ElementType = MET_FLOAT"
    "ElementDataFile = fig2.raw")
deformcast_cli_test(SynthFig2Nifti EXIT 0 SETUP fig2_nii
  ARGS synth --preset fig2 -o "${cli_dir}/fig2.nii.gz"
  OUTPUT "${cli_dir}/fig2.nii.gz")
deformcast_cli_test(SynthHelp EXIT 0 ARGS synth --help)
deformcast_cli_test(SynthUnknownPreset EXIT 2 STDERR "unknown preset 'fig9'"
  ARGS synth --preset fig9 -o "${cli_dir}/fig9.vti")
deformcast_cli_test(SynthMissingPreset EXIT 2 STDERR "missing --preset"
  ARGS synth -o "${cli_dir}/none.vti")
deformcast_cli_test(SynthMissingOutput EXIT 2 STDERR "missing -o" ARGS synth --preset fig2)
deformcast_cli_test(SynthOptionWithoutValue EXIT 2 STDERR "--preset needs a value"
  ARGS synth -o "${cli_dir}/none.vti" --preset)
deformcast_cli_test(SynthUnknownOption EXIT 2 STDERR "unknown option '--bogus'"
  ARGS synth --bogus --preset fig2 -o "${cli_dir}/none.vti")
deformcast_cli_test(SynthUnknownExtension EXIT 2 STDERR "'${cli_dir}/fig2.png': unknown extension"
  ARGS synth --preset fig2 -o "${cli_dir}/fig2.png")
deformcast_cli_test(SynthUnwritable EXIT 2 STDERR "'${cli_dir}/no/such/directory/fig2.vti'"
  ARGS synth --preset fig2 -o "${cli_dir}/no/such/directory/fig2.vti")

# ---- measures
deformcast_cli_test(MeasuresVti EXIT 0 REQUIRES fig2_vti
  ARGS measures --field "${cli_dir}/fig2.vti" -o "${cli_dir}/measures.vti"
  OUTPUT "${cli_dir}/measures.vti"
  CONTAINS "Name=\"Displacement\"" "Name=\"Growth\"" "Name=\"Determinant\"" "Name=\"Magnitude\""
    "Name=\"FoldMask\"")
deformcast_cli_test(MeasuresGaussianMhd EXIT 0 REQUIRES fig2_mhd SETUP growth_mhd
  ARGS measures --field "${cli_dir}/fig2.mhd" --method gaussian --sigma 4,4,0.6 --array Growth
    -o "${cli_dir}/growth.mhd"
  OUTPUT "${cli_dir}/growth.mhd"
  CONTAINS "DimSize = 64 64 64" "ElementType = MET_FLOAT" "ElementDataFile = growth.raw")
deformcast_cli_test(MeasuresNiftiTiming EXIT 0 REQUIRES fig2_nii
  ARGS measures --field "${cli_dir}/fig2.nii.gz" --scale 2.5 --reverse --timing --array Determinant
    -o "${cli_dir}/determinant.nii.gz"
  STDERR "^compute_seconds=[0-9.e+-]+\n$"
  OUTPUT "${cli_dir}/determinant.nii.gz")
deformcast_cli_test(MeasuresFoldMaskMha EXIT 0 REQUIRES fig2_vti
  ARGS measures --field "${cli_dir}/fig2.vti" --array FoldMask -o "${cli_dir}/folds.mha"
  OUTPUT "${cli_dir}/folds.mha"
  CONTAINS "ElementType = MET_UCHAR" "ElementDataFile = LOCAL")
deformcast_cli_test(MeasuresHelp EXIT 0 ARGS measures --help)

# Bad input: each names the file.
deformcast_cli_test(MeasuresMissingField EXIT 2 STDERR "'${cli_dir}/missing.mhd': no such file"
  ARGS measures --field "${cli_dir}/missing.mhd" -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresGarbageField EXIT 2
  STDERR "'${cli_dir}/garbage.mha': .*not a MetaImage header"
  MAKE_FILE "${cli_dir}/garbage.mha" MAKE_CONTENT "this is not an image\n"
  ARGS measures --field "${cli_dir}/garbage.mha" -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresGarbageVti EXIT 2 STDERR "'${cli_dir}/garbage.vti': "
  MAKE_FILE "${cli_dir}/garbage.vti" MAKE_CONTENT "<VTKFile type=\"ImageData\"><ImageData"
  ARGS measures --field "${cli_dir}/garbage.vti" -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresEmptyField EXIT 2 STDERR "'${cli_dir}/empty.nii': the file is empty"
  MAKE_FILE "${cli_dir}/empty.nii"
  ARGS measures --field "${cli_dir}/empty.nii" -o "${cli_dir}/none.vti")
set(cli_header "NDims = 3\nDimSize = 8 8 8\nElementNumberOfChannels = 3\nElementType = MET_FLOAT\n")
deformcast_cli_test(MeasuresTruncatedField EXIT 2 STDERR "'${cli_dir}/truncated.mha': truncated"
  MAKE_FILE "${cli_dir}/truncated.mha" MAKE_CONTENT "${cli_header}ElementDataFile = LOCAL\nabc"
  ARGS measures --field "${cli_dir}/truncated.mha" -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresZeroSpacing EXIT 2
  STDERR "'${cli_dir}/flat.mhd': ElementSpacing must be positive"
  MAKE_FILE "${cli_dir}/flat.mhd"
  MAKE_CONTENT "${cli_header}ElementSpacing = 1 0 1\nElementDataFile = fig2.raw\n"
  ARGS measures --field "${cli_dir}/flat.mhd" -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresScalarField EXIT 2 REQUIRES growth_mhd
  STDERR "'${cli_dir}/growth.mhd': no 3-component point array"
  ARGS measures --field "${cli_dir}/growth.mhd" -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresHugeSigma EXIT 2 REQUIRES fig2_vti STDERR "'${cli_dir}/fig2.vti': "
  ARGS measures --field "${cli_dir}/fig2.vti" --method gaussian --sigma 1e7 -o "${cli_dir}/none.vti")

# Bad usage.
deformcast_cli_test(MeasuresNeedsArray EXIT 2
  STDERR "'${cli_dir}/growth.nii' holds one array: choose it with --array"
  ARGS measures --field "${cli_dir}/fig2.vti" -o "${cli_dir}/growth.nii")
deformcast_cli_test(MeasuresBadArray EXIT 2 STDERR "--array needs Growth, .* not 'Jacobian'"
  ARGS measures --field "${cli_dir}/fig2.vti" --array Jacobian -o "${cli_dir}/jacobian.mhd")
deformcast_cli_test(MeasuresBadMethod EXIT 2 STDERR "--method needs central or gaussian, not 'sobel'"
  ARGS measures --field "${cli_dir}/fig2.vti" --method sobel -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresScaleBelowOne EXIT 2 STDERR "--scale needs H >= 1, not '0.5'"
  ARGS measures --field "${cli_dir}/fig2.vti" --scale 0.5 -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresNanScale EXIT 2 STDERR "--scale needs a finite number, not 'nan'"
  ARGS measures --field "${cli_dir}/fig2.vti" --scale nan -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresNegativeSigma EXIT 2 STDERR "--sigma needs sigmas >= 0"
  ARGS measures --field "${cli_dir}/fig2.vti" --method gaussian --sigma 2,-1,1 -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresTwoSigmas EXIT 2 STDERR "--sigma needs X,Y,Z or one number, not '1,2'"
  ARGS measures --field "${cli_dir}/fig2.vti" --method gaussian --sigma 1,2 -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresScaleWithGaussian EXIT 2 STDERR "--scale does not apply to --method gaussian"
  ARGS measures --field "${cli_dir}/fig2.vti" --method gaussian --scale 2 -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresMissingFieldOption EXIT 2 STDERR "missing --field"
  ARGS measures -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresMissingOutput EXIT 2 STDERR "missing -o"
  ARGS measures --field "${cli_dir}/fig2.vti")
deformcast_cli_test(MeasuresUnknownOutput EXIT 2 STDERR "'${cli_dir}/growth.png': unknown extension"
  ARGS measures --field "${cli_dir}/fig2.vti" -o "${cli_dir}/growth.png")
deformcast_cli_test(MeasuresUnwritable EXIT 2 REQUIRES fig2_vti
  STDERR "'${cli_dir}/no/such/directory/m.vti'"
  ARGS measures --field "${cli_dir}/fig2.vti" -o "${cli_dir}/no/such/directory/m.vti")

# --array computes only what it names; LogDeterminant only when named.
deformcast_cli_test(MeasuresLogDeterminantMha EXIT 0 REQUIRES fig2_vti
  ARGS measures --field "${cli_dir}/fig2.vti" --array LogDeterminant -o "${cli_dir}/logdet.mha"
  OUTPUT "${cli_dir}/logdet.mha"
  CONTAINS "DimSize = 64 64 64" "ElementType = MET_FLOAT" "ElementDataFile = LOCAL")
deformcast_cli_test(MeasuresArrayListVti EXIT 0 REQUIRES fig2_vti
  ARGS measures --field "${cli_dir}/fig2.vti" --array Growth,LogDeterminant
    -o "${cli_dir}/growth-logdet.vti"
  OUTPUT "${cli_dir}/growth-logdet.vti"
  CONTAINS "Name=\"Displacement\"" "Name=\"Growth\"" "Name=\"LogDeterminant\"")
deformcast_cli_test(MeasuresUnknownArray EXIT 2
  STDERR "--array needs Growth, Determinant, Magnitude, FoldMask, LogDeterminant or NonDiffeomorphicVolume, not 'logdet'"
  ARGS measures --field "${cli_dir}/fig2.vti" --array Growth,logdet -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresEmptyArrayName EXIT 2 STDERR "--array needs .*, not ''"
  ARGS measures --field "${cli_dir}/fig2.vti" --array Growth, -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresTwoArraysOneFile EXIT 2
  STDERR "'${cli_dir}/two.mha' holds one array: choose it with --array"
  ARGS measures --field "${cli_dir}/fig2.vti" --array Growth,Determinant -o "${cli_dir}/two.mha")

# ---- render (needs X: the test command runs ctest under Xvfb)
function (deformcast_render_test name)
  deformcast_cli_test(${name} ${ARGN})
  set_tests_properties(Cli.${name} PROPERTIES LABELS "render")
endfunction ()
deformcast_render_test(RenderDefaultScene EXIT 0
  ARGS render -o "${cli_dir}/default.png" OUTPUT "${cli_dir}/default.png")
deformcast_render_test(RenderFieldAndScalarFiles EXIT 0 REQUIRES "fig2_vti;growth_mhd"
  ARGS render --scalar "${cli_dir}/growth.mhd" --field "${cli_dir}/fig2.vti" --focus magnitude
    --method gaussian --sigma 1.5,1.5,1 --reverse --no-folds --jitter --size 120,100
    -o "${cli_dir}/field-and-scalar.png"
  OUTPUT "${cli_dir}/field-and-scalar.png")
# The scalar's grid starts 30 voxels along x: rays cover both boxes, and a
# warning (the image still written, exit 0) says the grids overlap partly.
string(CONCAT shifted_header "ObjectType = Image\nNDims = 3\nBinaryData = True\n"
  "BinaryDataByteOrderMSB = False\nOffset = 30 0 0\nElementSpacing = 1 1 1\n"
  "DimSize = 64 64 64\nElementType = MET_FLOAT\nElementDataFile = growth.raw\n")
deformcast_render_test(RenderPartlyOverlappingScalar EXIT 0 REQUIRES "growth_mhd"
  MAKE_FILE "${cli_dir}/shifted-growth.mhd" MAKE_CONTENT "${shifted_header}"
  ARGS render --scalar "${cli_dir}/shifted-growth.mhd" --preset fig2 --size 64,64
    -o "${cli_dir}/partly-overlapping.png"
  STDERR "^render: warning: The scalar volume and the displacement field overlap only partly"
  OUTPUT "${cli_dir}/partly-overlapping.png")
deformcast_render_test(RenderPresetKnee EXIT 0
  ARGS render --preset knee --morph 1.5 --overlay 3 --overlay-color 0,0.6,0
    --contour-sharpness 6 --contour-color 0.2,0.1,0.1
    --contour-threshold 0.02,0.06 --contour-opacity 0.4 --focus-interest 0.05,0.3
    --focus-weight 0.7 --context-weight 0.9 --dynamic-interest 1,3 --dynamic-weight 0.5
    --size 48,48 -o "${cli_dir}/knee.png"
  OUTPUT "${cli_dir}/knee.png")
deformcast_render_test(RenderSmear EXIT 0
  ARGS render --preset knee --smear-length 3 --smear-samples 12 --smear-seed 5
    --smear-density 0.03 --smear-color 0.2,0.5,0.2 --smear-opacity 0.8 --overlay 2
    --size 48,48 -o "${cli_dir}/smear.png"
  OUTPUT "${cli_dir}/smear.png")
deformcast_cli_test(RenderBadSmearSamples EXIT 2 STDERR "--smear-samples needs a whole N in"
  ARGS render --smear-length 2 --smear-samples 2.5 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadSmearLength EXIT 2 STDERR "--smear-length needs L in"
  ARGS render --smear-length -1 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadInterest EXIT 2 STDERR "--focus-interest needs A,B with A <= B"
  ARGS render --focus-interest 0.3,0.1 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadSharpness EXIT 2 STDERR "--contour-sharpness needs K in"
  ARGS render --contour-sharpness 0.5 -o "${cli_dir}/none.png")
deformcast_render_test(RenderPresetFig6 EXIT 0
  ARGS render --preset fig6 --scale 2 --limb-darkening 0 --threshold 0.05 --size 64,64
    -o "${cli_dir}/fig6.png"
  OUTPUT "${cli_dir}/fig6.png")
deformcast_render_test(RenderStripesAndLighting EXIT 0
  ARGS render --preset fig6 --stripes --stripe-width 3 --stripe-color angle --lighting
    --threshold 0.1 --threshold-full 0.15 --opacity 1
    --light-azimuth 30 --light-elevation 20 --ambient 0.2 --diffuse 0.6 --specular 0.5
    --specular-power 30 --size 64,64 -o "${cli_dir}/fig6-stripes.png"
  OUTPUT "${cli_dir}/fig6-stripes.png")
deformcast_render_test(RenderStripesByMagnitude EXIT 0
  ARGS render --preset fig2 --focus magnitude --stripes --stripe-color magnitude
    --stripe-magnitude-max 2 --size 48,48 -o "${cli_dir}/fig2-stripes.png"
  OUTPUT "${cli_dir}/fig2-stripes.png")
deformcast_render_test(RenderStripesFixedColor EXIT 0
  ARGS render --preset fig2 --stripes --stripe-color 1,1,1 --size 48,48
    -o "${cli_dir}/fig2-white-stripes.png"
  OUTPUT "${cli_dir}/fig2-white-stripes.png")
deformcast_cli_test(RenderBadThresholdFull EXIT 2 STDERR "--threshold-full needs F above the threshold"
  ARGS render --threshold 0.2 --threshold-full 0.1 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadStripeWidth EXIT 2 STDERR "--stripe-width needs W > 0"
  ARGS render --stripes --stripe-width 0 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadStripeColor EXIT 2 STDERR "--stripe-color"
  ARGS render --stripes --stripe-color sideways -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadSpecularPower EXIT 2 STDERR "--specular-power needs P in \\[1, 128\\]"
  ARGS render --lighting --specular-power 500 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadLightAngle EXIT 2 STDERR "--light-azimuth"
  ARGS render --lighting --light-azimuth north -o "${cli_dir}/none.png")
deformcast_cli_test(RenderHelp EXIT 0 ARGS render --help)
deformcast_cli_test(RenderMissingOutput EXIT 2 STDERR "missing -o" ARGS render --preset fig2)
deformcast_cli_test(RenderFieldAndPreset EXIT 2 STDERR "not both"
  ARGS render --field "${cli_dir}/fig2.vti" --preset fig2 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderUnknownPreset EXIT 2 STDERR "unknown preset 'fig9'"
  ARGS render --preset fig9 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadFocus EXIT 2 STDERR "--focus needs growth or magnitude"
  ARGS render --focus shear -o "${cli_dir}/none.png")
deformcast_cli_test(RenderScaleWithGaussian EXIT 2 STDERR "--scale does not apply"
  ARGS render --method gaussian --scale 2 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadColor EXIT 2 STDERR "--grow-color needs R,G,B"
  ARGS render --grow-color 2,0,0 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadSize EXIT 2 STDERR "--size needs W,H"
  ARGS render --size 10x10 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderMissingField EXIT 2 STDERR "'${cli_dir}/absent.vti'"
  ARGS render --field "${cli_dir}/absent.vti" -o "${cli_dir}/none.png")
deformcast_cli_test(RenderScalarAsField EXIT 2 STDERR "no 3-component point array"
  REQUIRES growth_mhd
  ARGS render --field "${cli_dir}/growth.mhd" -o "${cli_dir}/none.png")
deformcast_cli_test(RenderFieldAsScalar EXIT 2 STDERR "no 1-component point scalars"
  REQUIRES fig2_mhd
  ARGS render --scalar "${cli_dir}/fig2.mhd" -o "${cli_dir}/none.png")
deformcast_cli_test(RenderMalformedField EXIT 2 STDERR "'${cli_dir}/garbage.mhd'"
  MAKE_FILE "${cli_dir}/garbage.mhd" MAKE_CONTENT "this is not a MetaImage header"
  ARGS render --field "${cli_dir}/garbage.mhd" -o "${cli_dir}/none.png")

# ---- NIfTI vector conventions (the files TestDeformationNIfTIConventions
# writes): the frame follows the intent code; --vector-frame overrides it.
set(conventions "${deformcast_test_output_dir}/convention")
deformcast_cli_test(MeasuresNiftiDispvect EXIT 0 REQUIRES nifti_conventions
  ARGS measures --field "${conventions}-dispvect.nii" -o "${cli_dir}/dispvect.vti"
  OUTPUT "${cli_dir}/dispvect.vti"
  CONTAINS "Name=\"Determinant\" format=\"appended\" RangeMin=\"0.934" "RangeMax=\"2.157")
deformcast_cli_test(MeasuresNiftiNoIntentWarns EXIT 0 REQUIRES nifti_conventions
  STDERR "^deformcast: warning: '[^']*convention-no-intent.nii': intent code 0 does not say the vectors' frame: read as ITK's LPS displacements"
  ARGS measures --field "${conventions}-no-intent.nii" -o "${cli_dir}/no-intent.vti")
deformcast_cli_test(MeasuresNiftiNamedFrame EXIT 0 REQUIRES nifti_conventions
  ARGS measures --field "${conventions}-no-intent-named-ras.nii" --vector-frame ras
    -o "${cli_dir}/named-ras.vti"
  OUTPUT "${cli_dir}/named-ras.vti"
  CONTAINS "RangeMax=\"2.157")
deformcast_cli_test(MeasuresNiftiFourDimensionalWarns EXIT 0 REQUIRES nifti_conventions
  STDERR "warning: '[^']*convention-dispvect-4d.nii': a 4-D X x Y x Z x 3 image, read as a vector field"
  ARGS measures --field "${conventions}-dispvect-4d.nii" -o "${cli_dir}/dispvect-4d.vti")
deformcast_cli_test(MeasuresNiftiFSLCoefficients EXIT 2 REQUIRES nifti_conventions
  STDERR "'[^']*refused-fsl-cubic.nii': intent 2007 \\(FSL_CUBIC_SPLINE_COEFFICIENTS\\) holds FSL coefficients, not a displacement field: convert it with 'fnirtfileutils"
  ARGS measures --field "${deformcast_test_output_dir}/refused-fsl-cubic.nii"
    -o "${cli_dir}/refused.vti")
deformcast_cli_test(MeasuresBadVectorFrame EXIT 2
  STDERR "measures: option --vector-frame needs ras or lps, not 'xyz'"
  ARGS measures --field "${conventions}-dispvect.nii" --vector-frame xyz -o "${cli_dir}/bad.vti")
deformcast_render_test(RenderNiftiNamedFrame EXIT 0 REQUIRES nifti_conventions
  ARGS render --field "${conventions}-dispvect.nii" --vector-frame ras -o "${cli_dir}/dispvect.png"
  OUTPUT "${cli_dir}/dispvect.png")
# scl_slope 2, scl_inter 0.5 over int16 vectors 1, -2, -5 at voxel 0: the
# real values; a NaN slope is refused.
set(scaled "${deformcast_test_output_dir}/scaled")
deformcast_cli_test(ProbeNiftiScaled EXIT 0 REQUIRES nifti_conventions
  STDOUT "voxel: 0 0 0 .*\nu: 2\\.5 -3\\.5 -9\\.5\n"
  ARGS probe --field "${scaled}-int16.nii" --point 0,0,0)
deformcast_cli_test(MeasuresNiftiNaNSlope EXIT 2 REQUIRES nifti_conventions
  STDERR "'${scaled}-refused-0.nii': scl_slope is nan: the stored values have no real ones"
  ARGS measures --field "${scaled}-refused-0.nii" -o "${cli_dir}/none.vti")

# ---- stats: the evaluation numbers (their values: Python/TestStatsCommand.py)
function (deformcast_ascii_vti path type values)
  set(${path} "<VTKFile type=\"ImageData\" version=\"0.1\"><ImageData WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"63 63 63\"><Piece Extent=\"0 1 0 1 0 1\"><PointData Scalars=\"m\"><DataArray type=\"${type}\" Name=\"m\" format=\"ascii\">${values}</DataArray></PointData></Piece></ImageData></VTKFile>\n" PARENT_SCOPE)
endfunction ()
deformcast_ascii_vti(empty_mask UInt8 "0 0 0 0 0 0 0 0")
deformcast_ascii_vti(fractional_labels Float32 "0 1 2 0.5 0 0 0 0")
deformcast_cli_test(StatsJson EXIT 0 REQUIRES fig2_vti
  STDOUT "^{\n  \"whole\": {\n    \"region\": \"whole\",\n    \"voxels\": 262144,.*\"folds_central\": 0,.*\"folds_digital\": 0,.*\"ndv\": 0,.*\"nonfinite\": 0\n  },\n  \"labels\": {}\n}\n$"
  ARGS stats --field "${cli_dir}/fig2.vti")
deformcast_cli_test(StatsCsv EXIT 0 REQUIRES fig2_vti
  STDOUT "^region,label,voxels,volume_mm3,det_min,.*,nonfinite\nwhole,-1,262144,262144,0\.4238[0-9]*,1\.9477[0-9]*,"
  ARGS stats --field "${cli_dir}/fig2.vti" --format csv)
deformcast_cli_test(StatsHelp EXIT 0 STDOUT "sdlogj_l2r.*--labels FILE" ARGS stats --help)
deformcast_cli_test(StatsMissingField EXIT 2 STDERR "stats: missing --field FILE" ARGS stats)
deformcast_cli_test(StatsBadFormat EXIT 2 REQUIRES fig2_vti
  STDERR "stats: option --format needs json or csv, not 'xml'"
  ARGS stats --field "${cli_dir}/fig2.vti" --format xml)
deformcast_cli_test(StatsMissingMask EXIT 2 REQUIRES fig2_vti
  STDERR "stats: '${cli_dir}/nothing.vti': no such file"
  ARGS stats --field "${cli_dir}/fig2.vti" --mask "${cli_dir}/nothing.vti")
deformcast_cli_test(StatsVectorMask EXIT 2 REQUIRES fig2_vti
  STDERR "stats: '${cli_dir}/fig2.vti': a mask needs one component per voxel"
  ARGS stats --field "${cli_dir}/fig2.vti" --mask "${cli_dir}/fig2.vti")
deformcast_cli_test(StatsEmptyMask EXIT 2 REQUIRES fig2_vti
  STDERR "stats: '${cli_dir}/fig2.vti' with the mask '${cli_dir}/empty-mask.vti': .*the mask selects no voxel of the field"
  MAKE_FILE "${cli_dir}/empty-mask.vti" MAKE_CONTENT "${empty_mask}"
  ARGS stats --field "${cli_dir}/fig2.vti" --mask "${cli_dir}/empty-mask.vti" -o "${cli_dir}/empty.json")
deformcast_cli_test(StatsFractionalLabels EXIT 2 REQUIRES fig2_vti
  STDERR "stats: '${cli_dir}/fig2.vti' with the label map '${cli_dir}/fractional-labels.vti': .*the label map holds 0\.5(0*), not a whole number"
  MAKE_FILE "${cli_dir}/fractional-labels.vti" MAKE_CONTENT "${fractional_labels}"
  ARGS stats --field "${cli_dir}/fig2.vti" --labels "${cli_dir}/fractional-labels.vti")
deformcast_cli_test(StatsUnwritable EXIT 2 REQUIRES fig2_vti
  STDERR "stats: cannot write '${cli_dir}/no/such/directory/stats.json'"
  ARGS stats --field "${cli_dir}/fig2.vti" -o "${cli_dir}/no/such/directory/stats.json")
add_test(NAME Cli.StatsProgressOnTerminal
  COMMAND "${CMAKE_COMMAND}" "-DTOOL=$<TARGET_FILE:deformcast>"
    "-DARGS=stats|--field|${cli_dir}/fig2.vti|-o|${cli_dir}/progress.json"
    "-DSHOWS=statistics \\[#+\\] 100% +[0-9.]+ s"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunInTerminal.cmake")
set_tests_properties(Cli.StatsProgressOnTerminal PROPERTIES LABELS "unit"
  FIXTURES_REQUIRED fig2_vti
  ENVIRONMENT "DEFORMCAST_PROGRESS_AFTER=0"
  SKIP_REGULAR_EXPRESSION "skipped: no pseudo-terminal on this machine")
deformcast_cli_test(MeasuresUnknownFoldCriterion EXIT 2 REQUIRES fig2_vti
  STDERR "measures: option --fold-criterion needs central or digital, not 'smooth'"
  ARGS measures --field "${cli_dir}/fig2.vti" --fold-criterion smooth -o "${cli_dir}/none.vti")
deformcast_cli_test(MeasuresVolumeWithoutDigital EXIT 2 REQUIRES fig2_vti
  STDERR "measures: --array NonDiffeomorphicVolume needs --fold-criterion digital"
  ARGS measures --field "${cli_dir}/fig2.vti" --array NonDiffeomorphicVolume -o "${cli_dir}/ndv.mha")

# ---- probe: the reference filter's values at the grid point nearest to a
# physical point. The expected values are those `measures` writes for the
# whole field there (float), so computing on a block around the point, as
# probe does, must change nothing, at a face too (the Gaussian at (1, 2, 3)).
deformcast_cli_test(ProbeSourceCentre EXIT 0 REQUIRES fig2_vti
  STDOUT "voxel: 18 18 32 \\(at 18 18 32, 0 away\\)\nu_at_point: [^\n]*\nu: [^\n]*\nJ: 1\\.248068[^\n]*\ndet_J: 1\\.947731[^\n]*\ngrowth: 0\\.486582[^\n]*\nfold: 0\n"
  ARGS probe --field "${cli_dir}/fig2.vti" --point 18,18,32)
deformcast_cli_test(ProbeGaussianNearFace EXIT 0 REQUIRES fig2_vti
  STDOUT "voxel: 1 2 3 .*det_J: 0\\.999861[^\n]*\ngrowth: -0\\.000138158"
  ARGS probe --field "${cli_dir}/fig2.vti" --point 1.2,1.9,3 --method gaussian --sigma 2)
deformcast_cli_test(ProbeBetweenVoxels EXIT 0 REQUIRES fig2_vti
  STDOUT "voxel: 18 18 32 \\(at 18 18 32, 0\\.4 away\\)\nu_at_point: 0\\.10595"
  ARGS probe --field "${cli_dir}/fig2.vti" --point 18.4,18,32)
deformcast_cli_test(ProbeOutside EXIT 2 REQUIRES fig2_vti
  STDERR "probe: '[^']*fig2.vti': the point \\(100 18 32\\) lies outside the field's grid"
  ARGS probe --field "${cli_dir}/fig2.vti" --point 100,18,32)
deformcast_cli_test(ProbeMissingPoint EXIT 2 STDERR "probe: missing --point X,Y,Z"
  ARGS probe --field "${cli_dir}/fig2.vti")
deformcast_cli_test(ProbeHelp EXIT 0 STDOUT "--point X,Y,Z" ARGS probe --help)


# ---- bad input of every kind
include(BadInput.cmake)
include(RenderOutputsTests.cmake)
include(SliceTests.cmake)
include(BrainExampleTest.cmake)
include(TransformTests.cmake)

# ---- Examples/Explore: its offscreen path replays keys and renders a frame
#   deformcast_explore_test(name LABEL label EXIT code ARGS arg...
#     [STDOUT regex] [STDERR regex] [OUTPUT file])
function (deformcast_explore_test name)
  cmake_parse_arguments(PARSE_ARGV 1 explore "" "LABEL;EXIT;STDOUT;STDERR;OUTPUT" "ARGS")
  string(REPLACE ";" "|" joined_arguments "${explore_ARGS}")
  set(options "-DTOOL=$<TARGET_FILE:Explore>" "-DARGS=${joined_arguments}" "-DEXIT=${explore_EXIT}")
  foreach (option STDOUT STDERR OUTPUT)
    if (DEFINED explore_${option})
      list(APPEND options "-D${option}=${explore_${option}}")
    endif ()
  endforeach ()
  add_test(NAME Examples.${name}
    COMMAND "${CMAKE_COMMAND}" ${options} -DCONTAINS= -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDeformcast.cmake")
  set_tests_properties(Examples.${name} PROPERTIES LABELS "${explore_LABEL}")
endfunction ()
deformcast_explore_test(ExploreKeys LABEL render EXIT 0
  ARGS --offscreen --keys HGCTToYsLmxxpf -o "${cli_dir}/explore.png"
  STDOUT "^h 1.5, growth threshold 0.12, contour threshold 0.02\nmorph t 0.5, overlay on at t1 3.5\nsmear on of length 2.5, focus magnitude\nstripes by angle, lighting on, folds digital\nslice axial at 78 mm \\(voxel 19\\)\n$"
  OUTPUT "${cli_dir}/explore.png")
# Dragging h: each frame live, no measure recomputed, until it settles on
# the texture of the last h.
deformcast_explore_test(ExploreDrag LABEL render EXIT 0
  ARGS --offscreen --drag HH -o "${cli_dir}/explore-drag.png"
  STDOUT "^first frame: h 1, growth half texture, measures computed 1\ndrag H: h 1.5, growth live, measures computed 1\ndrag H: h 2, growth live, measures computed 1\nsettled: h 2, growth half texture, measures computed 2\n"
  OUTPUT "${cli_dir}/explore-drag.png")
# The slice beside the volume: v cycles axial, coronal, sagittal (each plane
# keeps its voxel plane; all start at the field's middle one: 19 of 40
# along z, 24 of 49 along y and x), [ and ] move it a voxel plane (4 mm
# along z, 3.175 mm along y and x), and it stops at the field's ends. The
# keys hold as many [ as ] and each [ before the ] it balances: CMake's
# lists do not split at a ; inside brackets.
deformcast_explore_test(ExploreSliceKeys LABEL render EXIT 0
  ARGS --offscreen --keys "[[[[[v]]v]]]v" -o "${cli_dir}/explore-slice-keys.png"
  STDOUT "\nslice axial at 58 mm \\(voxel 14\\)\n$"
  OUTPUT "${cli_dir}/explore-slice-keys.png")
deformcast_explore_test(ExploreSliceSagittal LABEL render EXIT 0
  ARGS --offscreen --keys "[[[[[v]]v]]]" -o "${cli_dir}/explore-slice-sagittal.png"
  STDOUT "\nslice sagittal at 86.325 mm \\(voxel 27\\)\n$"
  OUTPUT "${cli_dir}/explore-slice-sagittal.png")
deformcast_explore_test(ExploreSliceEnds LABEL render EXIT 0
  ARGS --offscreen --keys "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[v]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]v"
    -o "${cli_dir}/explore-slice-ends.png"
  STDOUT "\nslice sagittal at 76.8 mm \\(voxel 24\\)\n$"
  OUTPUT "${cli_dir}/explore-slice-ends.png")
deformcast_explore_test(ExploreSliceEndsAxial LABEL render EXIT 0
  ARGS --offscreen --keys "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[v]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]vv"
    -o "${cli_dir}/explore-slice-ends-axial.png"
  STDOUT "\nslice axial at 2 mm \\(voxel 0\\)\n$"
  OUTPUT "${cli_dir}/explore-slice-ends-axial.png")
deformcast_explore_test(ExploreSliceEndsCoronal LABEL render EXIT 0
  ARGS --offscreen --keys "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[v]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]"
    -o "${cli_dir}/explore-slice-ends-coronal.png"
  STDOUT "\nslice coronal at 153 mm \\(voxel 48\\)\n$"
  OUTPUT "${cli_dir}/explore-slice-ends-coronal.png")
# The hover readout over the growth blob (118, 76.8, 76 mm; det J 1.3^3 at
# its centre) in the coronal plane through it: the readout's values are
# probe's at its point (CheckExploreHover.cmake), and it is growth.
deformcast_cli_test(SynthKnee EXIT 0 SETUP knee_vti
  ARGS synth --preset knee -o "${cli_dir}/knee.vti"
  OUTPUT "${cli_dir}/knee.vti")
set(explore_hover_args --offscreen --keys v --hover 520,150 -o "${cli_dir}/explore-hover.png")
deformcast_explore_test(ExploreHover LABEL render EXIT 0 ARGS ${explore_hover_args}
  STDOUT "\nslice coronal at 76.8 mm \\(voxel 24\\)\nhover 520,150:\npoint: [^\n]*\nvoxel: [^\n]*\nu_at_point: [^\n]*\nu: [^\n]*\ndet_J: (1\\.[3-9]|2\\.)[^\n]*\ngrowth: 0\\.[^\n]*\nfold: 0\ndigital_fold: 0\n$"
  OUTPUT "${cli_dir}/explore-hover.png")
set_tests_properties(Examples.ExploreHover PROPERTIES FIXTURES_SETUP explore_hover_png)
# Its own -o: ctest -j may run it beside ExploreHover, whose image is checked.
list(TRANSFORM explore_hover_args REPLACE "explore-hover.png$" "explore-hover-probe.png")
string(REPLACE ";" "|" joined_hover_args "${explore_hover_args}")
add_test(NAME Examples.ExploreHoverMatchesProbe
  COMMAND "${CMAKE_COMMAND}" "-DEXPLORE=$<TARGET_FILE:Explore>" "-DARGS=${joined_hover_args}"
    "-DPROBE=$<TARGET_FILE:deformcast>" "-DFIELD=${cli_dir}/knee.vti"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckExploreHover.cmake")
set_tests_properties(Examples.ExploreHoverMatchesProbe PROPERTIES LABELS "render"
  FIXTURES_REQUIRED knee_vti)
# The window with the slice view (600 x 300: volume left, slice right): the
# plane's green outline in the volume half, growth's blue in the slice half
# (the blob), and the readout's text, white, at the slice's bottom left.
deformcast_image_check(ExploreHoverOutline FIXTURES explore_hover_png
  CHECK count "${cli_dir}/explore-hover.png" outline 0.002 0.2 0,0,299,299)
deformcast_image_check(ExploreHoverNoOutlineInSlice FIXTURES explore_hover_png
  CHECK count "${cli_dir}/explore-hover.png" outline 0 0 300,0,599,299)
deformcast_image_check(ExploreHoverSliceGrowth FIXTURES explore_hover_png
  CHECK count "${cli_dir}/explore-hover.png" growth 0.003 0.05 300,0,599,299)
deformcast_explore_test(ExploreHoverWithoutOffscreen LABEL unit EXIT 2 ARGS --hover 1,2
  STDERR "Explore: --hover needs --offscreen")
deformcast_explore_test(ExploreBadHover LABEL unit EXIT 2
  ARGS --offscreen --hover 12 -o "${cli_dir}/explore-bad.png"
  STDERR "Explore: --hover needs X,Y, a pixel of OUT.png, not '12'")
deformcast_explore_test(ExploreBadKey LABEL unit EXIT 2
  ARGS --offscreen --keys q -o "${cli_dir}/explore-bad.png"
  STDERR "Explore: 'q' is not a key of this example")

# Where VTK renders through X alone, render says so without a display and
# exits 2; elsewhere every render test here runs without one.
if (NOT deformcast_renders_without_display)
  deformcast_cli_test(RenderNeedsDisplay EXIT 2
    STDERR "render: no X display for OpenGL \\(this VTK renders through X only: run it under xvfb-run -a\\)"
    ARGS render --preset fig2 -o "${cli_dir}/none.png")
  set_tests_properties(Cli.RenderNeedsDisplay PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endif ()

deformcast_finish_test_folder()
