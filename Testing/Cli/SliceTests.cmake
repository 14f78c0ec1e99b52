# Tests of deformcast slice (included by CMakeLists.txt, whose
# deformcast_cli_test and deformcast_render_test they use): every feature
# writes its image, a plane outside the field and bad options are refused
# with one line naming the file or the option. The images themselves are
# held to baselines by Testing/Cxx/TestSliceView*.
deformcast_render_test(SliceEveryFeature EXIT 0 REQUIRES fig2_vti
  ARGS slice --field "${cli_dir}/fig2.vti" --plane axial --overlay growth --threshold 0.05
    --overlay-opacity 0.8 --fold-criterion digital --grid 4 --glyphs 6 --glyph-scale 3
    --isolines 0.5,1 --legend --convention neurological --size 120,100
    -o "${cli_dir}/slice-features.png"
  OUTPUT "${cli_dir}/slice-features.png")
deformcast_render_test(SliceAllPlanesKnee EXIT 0
  ARGS slice --preset knee --plane all --overlay magnitude --window 0.8 --level 0.4 --size 64,64
    -o "${cli_dir}/slice-knee.png"
  OUTPUT "${cli_dir}/slice-knee.png")
foreach (overlay logdet det folds none)
  deformcast_render_test(SliceOverlay_${overlay} EXIT 0 REQUIRES fig2_mhd
    ARGS slice --field "${cli_dir}/fig2.mhd" --plane coronal --index 20 --overlay ${overlay}
      --size 48,48 -o "${cli_dir}/slice-${overlay}.png"
    OUTPUT "${cli_dir}/slice-${overlay}.png")
endforeach ()

# A plane outside the field: refused, naming the file and the field's span.
deformcast_cli_test(SliceOutsideTheField EXIT 2 REQUIRES fig2_vti
  STDERR "^deformcast: slice: '${cli_dir}/fig2.vti': the sagittal plane at 70 mm lies outside the field \\(0 to 63 mm along x\\)"
  ARGS slice --field "${cli_dir}/fig2.vti" --plane sagittal --position 70 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceIndexOutsideTheField EXIT 2 REQUIRES fig2_vti
  STDERR "'${cli_dir}/fig2.vti': --index 64 is not a voxel plane of the field"
  ARGS slice --field "${cli_dir}/fig2.vti" --plane axial --index 64 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceMissingFieldFile EXIT 2 STDERR "'${cli_dir}/missing.vti': no such file"
  ARGS slice --field "${cli_dir}/missing.vti" -o "${cli_dir}/none.png")

# Bad options, each named.
deformcast_cli_test(SliceBadPlane EXIT 2 STDERR "--plane needs axial, coronal, sagittal or all, not 'oblique'"
  ARGS slice --preset fig2 --plane oblique -o "${cli_dir}/none.png")
deformcast_cli_test(SliceBadOverlay EXIT 2 STDERR "--overlay needs growth, .* not 'jacobian'"
  ARGS slice --preset fig2 --overlay jacobian -o "${cli_dir}/none.png")
deformcast_cli_test(SliceBadOpacity EXIT 2 STDERR "--overlay-opacity needs A in \\[0, 1\\], not '2'"
  ARGS slice --preset fig2 --overlay-opacity 2 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceNegativeThreshold EXIT 2 STDERR "--threshold needs T >= 0, not '-1'"
  ARGS slice --preset fig2 --threshold -1 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceBadFoldCriterion EXIT 2 STDERR "--fold-criterion"
  ARGS slice --preset fig2 --fold-criterion sometimes -o "${cli_dir}/none.png")
deformcast_cli_test(SliceZeroGrid EXIT 2 STDERR "--grid needs MM > 0, not '0'"
  ARGS slice --preset fig2 --grid 0 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceNanGlyphs EXIT 2 STDERR "--glyphs needs a finite number, not 'nan'"
  ARGS slice --preset fig2 --glyphs nan -o "${cli_dir}/none.png")
deformcast_cli_test(SliceBadIsolines EXIT 2 STDERR "--isolines needs levels > 0 in mm, comma-separated, not '1,,2'"
  ARGS slice --preset fig2 --isolines 1,,2 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceBadConvention EXIT 2 STDERR "--convention needs radiological or neurological, not 'surgical'"
  ARGS slice --preset fig2 --convention surgical -o "${cli_dir}/none.png")
deformcast_cli_test(SliceWindowWithoutLevel EXIT 2 STDERR "give --window W and --level L together"
  ARGS slice --preset fig2 --window 2 -o "${cli_dir}/none.png")
deformcast_cli_test(SlicePositionAndIndex EXIT 2 STDERR "give --position MM or --index I, not both"
  ARGS slice --preset fig2 --position 3 --index 3 -o "${cli_dir}/none.png")
deformcast_cli_test(SlicePositionWithAllPlanes EXIT 2 STDERR "--position and --index need one plane"
  ARGS slice --preset fig2 --plane all --position 3 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceBadSize EXIT 2 STDERR "--size needs W,H between 16 and 8192, not '10,10'"
  ARGS slice --preset fig2 --size 10,10 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceNotPng EXIT 2 STDERR "'${cli_dir}/slice.jpg': unknown extension"
  ARGS slice --preset fig2 -o "${cli_dir}/slice.jpg")
deformcast_cli_test(SliceMissingOutput EXIT 2 STDERR "slice: missing -o OUT.png"
  ARGS slice --preset fig2)
deformcast_cli_test(SliceMissingField EXIT 2 STDERR "slice: missing --field FILE"
  ARGS slice -o "${cli_dir}/none.png")
deformcast_cli_test(SliceFieldAndPreset EXIT 2 STDERR "give --field FILE or --preset NAME, not both"
  ARGS slice --field "${cli_dir}/fig2.vti" --preset fig2 -o "${cli_dir}/none.png")
deformcast_cli_test(SliceUnwritable EXIT 2 STDERR "'${cli_dir}/no/such/directory/slice.png': cannot write"
  ARGS slice --preset fig2 --size 32,32 -o "${cli_dir}/no/such/directory/slice.png")
set_tests_properties(Cli.SliceUnwritable PROPERTIES LABELS "render")
