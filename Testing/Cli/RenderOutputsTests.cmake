# Tests of deformcast render's camera, frame sequences, animation, legend,
# tissue mask, progress bar and --help (included by CMakeLists.txt, whose
# deformcast_cli_test and deformcast_render_test they use). Where the image
# matters, CheckImages looks at it.
add_executable(CheckImages CheckImages.cxx)
target_link_libraries(CheckImages PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage)

# deformcast_image_check(NAME FIXTURES fixture... CHECK arg...)
function (deformcast_image_check name)
  cmake_parse_arguments(PARSE_ARGV 1 image "" "" "FIXTURES;CHECK")
  add_test(NAME Cli.${name} COMMAND CheckImages ${image_CHECK})
  set_tests_properties(Cli.${name} PROPERTIES LABELS "render"
    FIXTURES_REQUIRED "${image_FIXTURES}")
endfunction ()

# ---- camera. fig2's exact rotation at (46, 18, 32) moves up to 1.9 voxels,
# everything else at most 1.2: a magnitude focus from 1.4 shows it alone, to
# the patient's left (+x) of the centre and anterior (-y) at mid height.
set(rotation_only --preset fig2 --focus magnitude --threshold 1.4 --opacity 1 --size 96,96)
foreach (view axial coronal sagittal)
  deformcast_render_test(RenderView_${view} EXIT 0 SETUP view_${view}
    ARGS render ${rotation_only} --view ${view} --parallel -o "${cli_dir}/view-${view}.png"
    OUTPUT "${cli_dir}/view-${view}.png")
endforeach ()
# Axial from the feet: left on the right, anterior up. Coronal from the
# front: left on the right. Sagittal from the left: anterior on the left.
deformcast_image_check(ViewAxialOrientation FIXTURES view_axial
  CHECK offset "${cli_dir}/view-axial.png" 1 -1)
deformcast_image_check(ViewCoronalOrientation FIXTURES view_coronal
  CHECK offset "${cli_dir}/view-coronal.png" 1 0)
deformcast_image_check(ViewSagittalOrientation FIXTURES view_sagittal
  CHECK offset "${cli_dir}/view-sagittal.png" -1 0)
# A half turn of azimuth from the axial view looks from the head: left and
# right swap, anterior stays up.
deformcast_render_test(RenderViewAxialTurned EXIT 0 SETUP view_axial_turned
  ARGS render ${rotation_only} --view axial --azimuth 180 --parallel
    -o "${cli_dir}/view-axial-turned.png"
  OUTPUT "${cli_dir}/view-axial-turned.png")
deformcast_image_check(ViewAzimuthTurns FIXTURES view_axial_turned
  CHECK offset "${cli_dir}/view-axial-turned.png" -1 -1)
deformcast_render_test(RenderViewPerspective EXIT 0 SETUP view_perspective
  ARGS render ${rotation_only} --view axial --zoom 1.5 -o "${cli_dir}/view-perspective.png"
  OUTPUT "${cli_dir}/view-perspective.png")
deformcast_image_check(ParallelDiffersFromPerspective FIXTURES view_axial view_perspective
  CHECK differ "${cli_dir}/view-axial.png" "${cli_dir}/view-perspective.png" 0.005)
deformcast_cli_test(RenderBadView EXIT 2 STDERR "--view needs axial, coronal or sagittal, not 'top'"
  ARGS render --view top -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadZoom EXIT 2 STDERR "--zoom needs F > 0, not '0'"
  ARGS render --zoom 0 -o "${cli_dir}/none.png")

# ---- orbit: frame 0 is the single image, the next ones turn.
set(small_knee --preset knee --size 48,48)
deformcast_render_test(RenderSingleKnee EXIT 0 SETUP single_knee
  ARGS render ${small_knee} -o "${cli_dir}/single-knee.png" OUTPUT "${cli_dir}/single-knee.png")
deformcast_render_test(RenderOrbit EXIT 0 SETUP orbit STDERR "^$"
  ARGS render ${small_knee} --orbit 3 -o "${cli_dir}/orbit.png"
  STDOUT "wrote [^\n]*orbit_000.png\nwrote [^\n]*orbit_001.png\nwrote [^\n]*orbit_002.png\n$"
  OUTPUT "${cli_dir}/orbit_002.png")
deformcast_image_check(OrbitFirstFrameIsTheImage FIXTURES orbit single_knee
  CHECK same "${cli_dir}/orbit_000.png" "${cli_dir}/single-knee.png")
deformcast_image_check(OrbitFramesTurn FIXTURES orbit
  CHECK differ "${cli_dir}/orbit_000.png" "${cli_dir}/orbit_001.png" 0.02)
deformcast_cli_test(RenderBadOrbit EXIT 2 STDERR "--orbit needs a whole N in \\[1, 3600\\], not '0'"
  ARGS render --orbit 0 -o "${cli_dir}/none.png")

# ---- morph frames: t from 0 to --morph, the ends the single images at
# those t.
deformcast_render_test(RenderMorphEnd EXIT 0 SETUP morph_end
  ARGS render ${small_knee} --morph 3 -o "${cli_dir}/morph-end.png"
  OUTPUT "${cli_dir}/morph-end.png")
deformcast_render_test(RenderMorphFrames EXIT 0 SETUP morph_frames
  ARGS render ${small_knee} --morph 3 --morph-frames 2 -o "${cli_dir}/morph.png"
  OUTPUT "${cli_dir}/morph_001.png")
deformcast_image_check(MorphFramesStartUnmorphed FIXTURES morph_frames single_knee
  CHECK same "${cli_dir}/morph_000.png" "${cli_dir}/single-knee.png")
deformcast_image_check(MorphFramesEndAtT1 FIXTURES morph_frames morph_end
  CHECK same "${cli_dir}/morph_001.png" "${cli_dir}/morph-end.png")
deformcast_image_check(MorphFramesMove FIXTURES morph_frames
  CHECK differ "${cli_dir}/morph_000.png" "${cli_dir}/morph_001.png" 0.01)
deformcast_cli_test(RenderMorphFramesNeedScalar EXIT 2 STDERR "--morph-frames needs a scalar"
  ARGS render --preset fig2 --morph-frames 3 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderOrbitAndMorphFrames EXIT 2 STDERR "not both"
  ARGS render --orbit 3 --morph-frames 3 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderOneMorphFrame EXIT 2 STDERR "--morph-frames needs a whole N in \\[2, 3600\\]"
  ARGS render --morph-frames 1 -o "${cli_dir}/none.png")

# ---- animation (setup.sh installs ImageMagick and ffmpeg): a GIF or an MP4 of the frames; with
# neither tool on PATH, one line says what to install, before any rendering.
deformcast_render_test(RenderOrbitGif EXIT 0
  ARGS render ${small_knee} --orbit 3 --fps 5 --animation "${cli_dir}/orbit.gif"
    -o "${cli_dir}/orbit-gif.png"
  OUTPUT "${cli_dir}/orbit.gif" CONTAINS "GIF89a")
deformcast_render_test(RenderOrbitMp4 EXIT 0 SETUP orbit_mp4
  ARGS render ${small_knee} --orbit 3 --fps 5 --animation "${cli_dir}/orbit.mp4"
    -o "${cli_dir}/orbit-mp4.png"
  OUTPUT "${cli_dir}/orbit.mp4")
add_test(NAME Cli.OrbitMp4HasEveryFrame
  COMMAND "${CMAKE_COMMAND}" "-DVIDEO=${cli_dir}/orbit.mp4" -DFRAMES=3 -DWIDTH=48 -DHEIGHT=48
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckVideo.cmake")
set_tests_properties(Cli.OrbitMp4HasEveryFrame PROPERTIES LABELS "render" FIXTURES_REQUIRED orbit_mp4)
deformcast_cli_test(RenderAnimationWithoutTools EXIT 2
  STDERR "'${cli_dir}/orbit.mp4': an MP4 needs ffmpeg on PATH, and none was found \\(apt-get install ffmpeg\\)"
  ARGS render --orbit 3 --animation "${cli_dir}/orbit.mp4" -o "${cli_dir}/none.png")
set_tests_properties(Cli.RenderAnimationWithoutTools PROPERTIES ENVIRONMENT "PATH=/nonexistent")
deformcast_cli_test(RenderGifWithoutTools EXIT 2
  STDERR "an animated GIF needs ImageMagick's convert or ffmpeg on PATH"
  ARGS render --orbit 3 --animation "${cli_dir}/orbit.gif" -o "${cli_dir}/none.png")
set_tests_properties(Cli.RenderGifWithoutTools PROPERTIES ENVIRONMENT "PATH=/nonexistent")
deformcast_cli_test(RenderAnimationNeedsFrames EXIT 2 STDERR "--animation needs --orbit N or --morph-frames N"
  ARGS render --animation "${cli_dir}/x.gif" -o "${cli_dir}/none.png")
deformcast_cli_test(RenderAnimationExtension EXIT 2 STDERR "'${cli_dir}/x.avi': unknown extension"
  ARGS render --orbit 2 --animation "${cli_dir}/x.avi" -o "${cli_dir}/none.png")
deformcast_cli_test(RenderBadFps EXIT 2 STDERR "--fps needs F in \\[1, 100\\]"
  ARGS render --orbit 2 --fps 0 -o "${cli_dir}/none.png")

# ---- legend: the bar holds the shrinkage colour, which the knee's growth
# scene barely shows without it.
deformcast_render_test(RenderLegend EXIT 0 SETUP legend
  ARGS render --preset knee --size 160,160 --legend -o "${cli_dir}/legend.png"
  OUTPUT "${cli_dir}/legend.png")
deformcast_render_test(RenderNoLegend EXIT 0 SETUP no_legend
  ARGS render --preset knee --size 160,160 -o "${cli_dir}/no-legend.png"
  OUTPUT "${cli_dir}/no-legend.png")
deformcast_image_check(LegendShowsShrinkage FIXTURES legend
  CHECK count "${cli_dir}/legend.png" shrinkage 0.01 1)
deformcast_image_check(NoLegendBarelyShrinkage FIXTURES no_legend
  CHECK count "${cli_dir}/no-legend.png" shrinkage 0 0.006)
deformcast_render_test(RenderLegendMagnitude EXIT 0
  ARGS render --preset fig2 --focus magnitude --legend --background 0,0,0 --size 96,96
    -o "${cli_dir}/legend-magnitude.png"
  OUTPUT "${cli_dir}/legend-magnitude.png")

# ---- tissue mask, on fig2 with its own growth as the scalar: where
# growth >= 0 is "tissue", the source (growth) stays and the sink
# (shrinkage) goes.
set(masked_scene --scalar "${cli_dir}/growth.mhd" --field "${cli_dir}/fig2.vti" --no-contours
  --view axial --size 96,96)
deformcast_render_test(RenderUnmasked EXIT 0 SETUP unmasked REQUIRES "fig2_vti;growth_mhd"
  ARGS render ${masked_scene} -o "${cli_dir}/unmasked.png" OUTPUT "${cli_dir}/unmasked.png")
deformcast_render_test(RenderMaskGrowing EXIT 0 SETUP mask_growing REQUIRES "fig2_vti;growth_mhd"
  ARGS render ${masked_scene} --mask-threshold 0 -o "${cli_dir}/mask-growing.png"
  OUTPUT "${cli_dir}/mask-growing.png")
deformcast_render_test(RenderMaskEverything EXIT 0 SETUP mask_everything
  REQUIRES "fig2_vti;growth_mhd"
  ARGS render ${masked_scene} --mask-threshold -2 -o "${cli_dir}/mask-everything.png"
  OUTPUT "${cli_dir}/mask-everything.png")
set_tests_properties(Cli.MeasuresFoldMaskMha PROPERTIES FIXTURES_SETUP fold_mask_mha)
deformcast_render_test(RenderMaskFileEmpty EXIT 0 SETUP mask_empty
  REQUIRES "fig2_vti;growth_mhd;fold_mask_mha"
  ARGS render ${masked_scene} --mask "${cli_dir}/folds.mha" -o "${cli_dir}/mask-empty.png"
  OUTPUT "${cli_dir}/mask-empty.png")
deformcast_image_check(UnmaskedShowsShrinkage FIXTURES unmasked
  CHECK count "${cli_dir}/unmasked.png" shrinkage 0.01 1)
deformcast_image_check(MaskKeepsGrowth FIXTURES unmasked mask_growing
  CHECK overlap "${cli_dir}/unmasked.png" "${cli_dir}/mask-growing.png" growth 0.8)
deformcast_image_check(MaskDropsShrinkage FIXTURES mask_growing
  CHECK count "${cli_dir}/mask-growing.png" shrinkage 0 0.001)
deformcast_image_check(MaskOfEverythingChangesNothing FIXTURES unmasked mask_everything
  CHECK same "${cli_dir}/unmasked.png" "${cli_dir}/mask-everything.png")
deformcast_image_check(EmptyMaskDrawsNothing FIXTURES mask_empty
  CHECK count "${cli_dir}/mask-empty.png" drawn 0 0)
deformcast_cli_test(RenderMaskNeedsScalar EXIT 2 STDERR "--mask-threshold needs a scalar"
  ARGS render --preset fig2 --mask-threshold 1 -o "${cli_dir}/none.png")
deformcast_cli_test(RenderMaskAndThreshold EXIT 2 STDERR "not both"
  ARGS render --preset knee --mask-threshold 1 --mask "${cli_dir}/folds.mha" -o "${cli_dir}/none.png")
string(REPEAT "A" 512 mask_voxels)
deformcast_cli_test(RenderMaskOtherGrid EXIT 2 REQUIRES fig2_vti growth_mhd
  STDERR "'${cli_dir}/small-mask.mha': the mask's grid \\(8 x 8 x 8\\) is not the scalar's \\(64 x 64 x 64\\)"
  MAKE_FILE "${cli_dir}/small-mask.mha"
  MAKE_CONTENT "NDims = 3\nDimSize = 8 8 8\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n${mask_voxels}"
  ARGS render ${masked_scene} --mask "${cli_dir}/small-mask.mha" -o "${cli_dir}/none.png")

# ---- progress: quiet into a pipe (the tests above hold stderr to empty or
# one line), shown on a terminal; DEFORMCAST_PROGRESS_AFTER=0 shows the bar
# of every step, however short, so that the test does not hang on timing.
add_test(NAME Cli.ProgressOnTerminal
  COMMAND "${CMAKE_COMMAND}" "-DTOOL=$<TARGET_FILE:deformcast>"
    "-DARGS=render|--preset|fig2|--size|32,32|--orbit|2|-o|${cli_dir}/progress.png"
    "-DSHOWS=uploading and rendering \\[.*frames \\[#+\\] 100% +[0-9.]+ s"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunInTerminal.cmake")
set_tests_properties(Cli.ProgressOnTerminal PROPERTIES LABELS "render"
  ENVIRONMENT "DEFORMCAST_PROGRESS_AFTER=0"
  SKIP_REGULAR_EXPRESSION "skipped: no pseudo-terminal on this machine")
deformcast_render_test(ProgressQuietInPipe EXIT 0 STDERR "^$"
  ARGS render --preset fig2 --size 32,32 --orbit 2 -o "${cli_dir}/quiet.png"
  OUTPUT "${cli_dir}/quiet_001.png")
set_tests_properties(Cli.ProgressQuietInPipe PROPERTIES ENVIRONMENT "DEFORMCAST_PROGRESS_AFTER=0")

# ---- every subcommand's --help gives every option's default; exit status.
foreach (command render measures probe slice stats synth)
  add_test(NAME Cli.HelpDefaults_${command}
    COMMAND "${CMAKE_COMMAND}" "-DTOOL=$<TARGET_FILE:deformcast>" "-DCOMMAND=${command}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckHelp.cmake")
  set_tests_properties(Cli.HelpDefaults_${command} PROPERTIES LABELS "unit")
endforeach ()
deformcast_cli_test(TopLevelHelp EXIT 0 STDOUT "commands:.*render.*measures.*probe.*slice.*stats.*synth"
  ARGS --help)
deformcast_cli_test(NoCommand EXIT 2 STDERR "no command given")
deformcast_cli_test(UnknownCommand EXIT 2 STDERR "unknown command 'draw'" ARGS draw)
