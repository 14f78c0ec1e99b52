# Bad input through the command line (README "Bad input DeformCast
# refuses"): each exits 2 with one line that names the file and the
# problem, or, where the input is odd but usable, warns and goes on.
# Included by CMakeLists.txt, whose deformcast_cli_test it uses.
set(lying "${deformcast_test_output_dir}/Lying")
set(field_header "DimSize = 4 3 2\nElementNumberOfChannels = 3\nElementType = MET_FLOAT\n")

# MetaImage headers that would overflow VTK 9.1's MetaIO or lie about their data.
string(REPEAT "1 " 50 fifty_ones)
string(REPEAT "0 " 2500 many_zeros)
deformcast_cli_test(BadInputManyDimensions EXIT 2
  STDERR "'${cli_dir}/many-dims.mha': NDims must be 1, 2 or 3"
  MAKE_FILE "${cli_dir}/many-dims.mha"
  MAKE_CONTENT "NDims = 50\nDimSize = ${fifty_ones}\nTransformMatrix = ${many_zeros}\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"
  ARGS measures --field "${cli_dir}/many-dims.mha" -o "${cli_dir}/none.vti")
string(REPEAT "x" 300 long_name)
deformcast_cli_test(BadInputLongString EXIT 2
  STDERR "'${cli_dir}/long-name.mha': Name is longer than 254 characters"
  MAKE_FILE "${cli_dir}/long-name.mha"
  MAKE_CONTENT "NDims = 3\nName = ${long_name}\n${field_header}ElementDataFile = LOCAL\n"
  ARGS measures --field "${cli_dir}/long-name.mha" -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputDimSizeBeyondInt EXIT 2
  STDERR "'${cli_dir}/beyond-int.mha': DimSize must hold whole numbers"
  MAKE_FILE "${cli_dir}/beyond-int.mha"
  MAKE_CONTENT "NDims = 3\nDimSize = 4 3 3000000000\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"
  ARGS render --field "${cli_dir}/beyond-int.mha" -o "${cli_dir}/none.png")
deformcast_cli_test(BadInputInfiniteOffset EXIT 2
  STDERR "'${cli_dir}/infinite-offset.mha': Offset needs 3 finite numbers"
  MAKE_FILE "${cli_dir}/infinite-offset.mha"
  MAKE_CONTENT "NDims = 3\nOffset = 0 inf 0\n${field_header}ElementDataFile = LOCAL\n"
  ARGS probe --field "${cli_dir}/infinite-offset.mha" --point 0,0,0)
deformcast_cli_test(BadInputNegativeSpacing EXIT 2
  STDERR "'${cli_dir}/negative-spacing.mha': ElementSpacing must be positive"
  MAKE_FILE "${cli_dir}/negative-spacing.mha"
  MAKE_CONTENT "NDims = 3\nElementSpacing = 1 -1 1\n${field_header}ElementDataFile = LOCAL\n"
  ARGS render --field "${cli_dir}/negative-spacing.mha" -o "${cli_dir}/none.png")
deformcast_cli_test(BadInputSingularDirection EXIT 2
  STDERR "'${cli_dir}/singular.mhd': .*singular"
  REQUIRES fig2_mhd
  MAKE_FILE "${cli_dir}/singular.mhd"
  MAKE_CONTENT "NDims = 3\nTransformMatrix = 1 0 0 1 0 0 0 0 1\nDimSize = 64 64 64\nElementNumberOfChannels = 3\nElementType = MET_FLOAT\nElementDataFile = fig2.raw\n"
  ARGS measures --field "${cli_dir}/singular.mhd" -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputNotAnImage EXIT 2
  STDERR "'${cli_dir}/tube.mha': ObjectType is 'Tube', not Image"
  MAKE_FILE "${cli_dir}/tube.mha"
  MAKE_CONTENT "ObjectType = Tube\nNDims = 3\n${field_header}ElementDataFile = LOCAL\n"
  ARGS measures --field "${cli_dir}/tube.mha" -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputCompressedWithoutSize EXIT 2
  STDERR "'${cli_dir}/compressed-no-size.mha': compressed LOCAL data needs CompressedDataSize"
  MAKE_FILE "${cli_dir}/compressed-no-size.mha"
  MAKE_CONTENT "NDims = 3\nCompressedData = True\n${field_header}ElementDataFile = LOCAL\nxyz"
  ARGS measures --field "${cli_dir}/compressed-no-size.mha" -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputAsciiVectors EXIT 2
  STDERR "'${cli_dir}/ascii-vectors.mha': ASCII data .* of more than one channel is not supported"
  MAKE_FILE "${cli_dir}/ascii-vectors.mha"
  MAKE_CONTENT "NDims = 3\nBinaryData = False\n${field_header}ElementDataFile = LOCAL\n${fifty_ones}${fifty_ones}\n"
  ARGS measures --field "${cli_dir}/ascii-vectors.mha" -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputFilePattern EXIT 2
  STDERR "'${cli_dir}/pattern.mhd': ElementDataFile 'slice%03d.raw 1 2 1': file patterns are not supported"
  MAKE_FILE "${cli_dir}/pattern.mhd"
  MAKE_CONTENT "NDims = 3\n${field_header}ElementDataFile = slice%03d.raw 1 2 1\n"
  ARGS measures --field "${cli_dir}/pattern.mhd" -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputMissingSlice EXIT 2
  STDERR "'${cli_dir}/missing-slice.mhd': .*cannot open slice"
  REQUIRES fig2_mhd
  MAKE_FILE "${cli_dir}/missing-slice.mhd"
  MAKE_CONTENT "NDims = 3\n${field_header}ElementDataFile = LIST\nfig2.raw\nno-such-slice.raw\n"
  ARGS measures --field "${cli_dir}/missing-slice.mhd" -o "${cli_dir}/none.vti")

# Files TestDeformationIOLyingHeaders writes: binary lies.
deformcast_cli_test(BadInputInflationBound EXIT 2 REQUIRES lying_headers
  STDERR "'${lying}Inflation.mha': truncated"
  ARGS measures --field "${lying}Inflation.mha" -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputInflatesShort EXIT 2 REQUIRES lying_headers
  STDERR "'${lying}InflatesShort.mha': the compressed data does not inflate"
  ARGS render --field "${lying}InflatesShort.mha" -o "${cli_dir}/none.png")
deformcast_cli_test(BadInputCorruptGzip EXIT 2 REQUIRES lying_headers
  STDERR "'${lying}CorruptBody.nii.gz': "
  ARGS measures --field "${lying}CorruptBody.nii.gz" -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputNiftiDataBeyondFile EXIT 2 REQUIRES lying_headers
  STDERR "'${lying}DataBeyondFile.nii': "
  ARGS render --scalar "${lying}DataBeyondFile.nii" --preset fig2 -o "${cli_dir}/none.png")

# .vti: fewer values than points, an infinite spacing; a 3-component array
# stored as the scalars (probe crashed on it) is a field all the same.
string(REPEAT "0.5 " 81 vti_values)
set(vti_begin "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n<ImageData WholeExtent=\"0 2 0 2 0 2\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 2 0 2 0 2\"><PointData Scalars=\"u\"><DataArray type=\"Float32\" Name=\"u\" NumberOfComponents=\"3\" format=\"ascii\">")
set(vti_end "</DataArray></PointData><CellData></CellData></Piece></ImageData></VTKFile>\n")
deformcast_cli_test(BadInputVtiFewValues EXIT 2
  STDERR "'${cli_dir}/few-values.vti': Error reading extent 0 2 0 2 0 2"
  MAKE_FILE "${cli_dir}/few-values.vti" MAKE_CONTENT "${vti_begin}0.5 0.5 0.5${vti_end}"
  ARGS measures --field "${cli_dir}/few-values.vti" -o "${cli_dir}/none.vti")
# VTK's reader would take spacing 1 for "inf": refused, naming the attribute.
string(REPLACE "Spacing=\"1 1 1\"" "Spacing=\"1 inf 1\"" vti_infinite_begin "${vti_begin}")
deformcast_cli_test(BadInputVtiInfiniteSpacing EXIT 2
  STDERR "'${cli_dir}/infinite-spacing.vti': Spacing must be 3 finite numbers, not '1 inf 1'"
  MAKE_FILE "${cli_dir}/infinite-spacing.vti" MAKE_CONTENT "${vti_infinite_begin}${vti_values}${vti_end}"
  ARGS probe --field "${cli_dir}/infinite-spacing.vti" --point 1,1,1)
deformcast_cli_test(ProbeFieldStoredAsScalars EXIT 0
  STDOUT "u: 0.5 0.5 0.5\n"
  MAKE_FILE "${cli_dir}/field-as-scalars.vti" MAKE_CONTENT "${vti_begin}${vti_values}${vti_end}"
  ARGS probe --field "${cli_dir}/field-as-scalars.vti" --point 1,1,1)

# Absurd parameters.
deformcast_cli_test(BadInputNaNSigma EXIT 2 STDERR "--sigma needs X,Y,Z or one number, not 'nan'"
  ARGS measures --field "${cli_dir}/fig2.vti" --method gaussian --sigma nan -o "${cli_dir}/none.vti")
deformcast_cli_test(BadInputZeroScale EXIT 2 STDERR "--scale needs H >= 1, not '0'"
  ARGS render --scale 0 -o "${cli_dir}/none.png")
deformcast_cli_test(BadInputNaNPoint EXIT 2 STDERR "--point needs X,Y,Z or one number, not 'nan,0,0'"
  ARGS probe --field "${cli_dir}/fig2.vti" --point nan,0,0)
deformcast_cli_test(BadInputHugeImage EXIT 2 STDERR "--size needs W,H between 16 and 8192"
  ARGS render --size 100000,100000 -o "${cli_dir}/none.png")
deformcast_cli_test(BadInputNaNThreshold EXIT 2 STDERR "--threshold needs a finite number, not 'nan'"
  ARGS render --threshold nan -o "${cli_dir}/none.png")

# Odd but usable: a scalar volume beside the field, not around it, warns
# and renders.
string(CONCAT far_scalar_header "NDims = 3\nOffset = 1000 0 0\nDimSize = 64 64 64\n"
  "ElementType = MET_FLOAT\nElementDataFile = growth.raw\n")
deformcast_render_test(RenderDisjointScalar EXIT 0 REQUIRES growth_mhd
  MAKE_FILE "${cli_dir}/far-growth.mhd" MAKE_CONTENT "${far_scalar_header}"
  ARGS render --scalar "${cli_dir}/far-growth.mhd" --preset fig2 --size 32,32
    -o "${cli_dir}/disjoint.png"
  STDERR "^render: warning: The scalar volume and the displacement field do not overlap"
  OUTPUT "${cli_dir}/disjoint.png")

# Where the focus and the contours read their measures: one of the words.
deformcast_cli_test(RenderBadGrowthStorage EXIT 2
  STDERR "render: option --growth-storage needs auto, live, half or float, not 'fast'"
  ARGS render --preset fig2 --growth-storage fast -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadScalarGradient EXIT 2
  STDERR "render: option --scalar-gradient needs auto, live or texture, not 'cached'"
  ARGS render --preset knee --scalar-gradient cached -o "${cli_dir}/none.png")
