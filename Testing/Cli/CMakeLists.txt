# End-to-end runs of the deformview command line (SPEC "Command line"):
# successful runs write their files with the expected arrays; bad usage and
# bad input exit 2 with one line on stderr that names the file.
set(cli_dir "${deformview_test_output_dir}/cli")
file(MAKE_DIRECTORY "${cli_dir}")

# deformview_cli_test(NAME EXIT status ARGS arg... [STDERR regex] [OUTPUT file]
#   [CONTAINS string...] [MAKE_FILE file MAKE_CONTENT text] [SETUP fixture]
#   [REQUIRES fixture...])
function (deformview_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 cli "" "EXIT;STDERR;OUTPUT;MAKE_FILE;MAKE_CONTENT;SETUP"
    "ARGS;CONTAINS;REQUIRES")
  string(REPLACE ";" "|" joined_arguments "${cli_ARGS}")
  string(REPLACE ";" "|" joined_contains "${cli_CONTAINS}")
  set(options "-DTOOL=$<TARGET_FILE:deformview>" "-DARGS=${joined_arguments}" "-DEXIT=${cli_EXIT}")
  foreach (option STDERR OUTPUT MAKE_FILE MAKE_CONTENT)
    if (DEFINED cli_${option})
      list(APPEND options "-D${option}=${cli_${option}}")
    endif ()
  endforeach ()
  add_test(NAME Cli.${name}
    COMMAND "${CMAKE_COMMAND}" ${options} "-DCONTAINS=${joined_contains}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDeformview.cmake")
  set_tests_properties(Cli.${name} PROPERTIES LABELS "unit")
  if (cli_SETUP)
    set_tests_properties(Cli.${name} PROPERTIES FIXTURES_SETUP ${cli_SETUP})
  endif ()
  if (cli_REQUIRES)
    set_tests_properties(Cli.${name} PROPERTIES FIXTURES_REQUIRED "${cli_REQUIRES}")
  endif ()
endfunction ()

# ---- synth
deformview_cli_test(SynthFig2 EXIT 0 SETUP fig2_vti
  ARGS synth --preset fig2 -o "${cli_dir}/fig2.vti"
  OUTPUT "${cli_dir}/fig2.vti"
  CONTAINS "WholeExtent=\"0 63 0 63 0 63\"" "Name=\"Displacement\"" "Name=\"AnalyticDeterminant\""
    "Name=\"AnalyticGrowth\"")
deformview_cli_test(SynthFig2Mhd EXIT 0 SETUP fig2_mhd
  ARGS synth --preset fig2 -o "${cli_dir}/fig2.mhd"
  OUTPUT "${cli_dir}/fig2.mhd"
  CONTAINS "DimSize = 64 64 64" "ElementNumberOfChannels = 3" "ElementType = MET_FLOAT"
    "ElementDataFile = fig2.raw")
deformview_cli_test(SynthFig2Nifti EXIT 0 SETUP fig2_nii
  ARGS synth --preset fig2 -o "${cli_dir}/fig2.nii.gz"
  OUTPUT "${cli_dir}/fig2.nii.gz")
deformview_cli_test(SynthHelp EXIT 0 ARGS synth --help)
deformview_cli_test(SynthUnknownPreset EXIT 2 STDERR "unknown preset 'fig9'"
  ARGS synth --preset fig9 -o "${cli_dir}/fig9.vti")
deformview_cli_test(SynthMissingPreset EXIT 2 STDERR "missing --preset"
  ARGS synth -o "${cli_dir}/none.vti")
deformview_cli_test(SynthMissingOutput EXIT 2 STDERR "missing -o" ARGS synth --preset fig2)
deformview_cli_test(SynthOptionWithoutValue EXIT 2 STDERR "--preset needs a value"
  ARGS synth -o "${cli_dir}/none.vti" --preset)
deformview_cli_test(SynthUnknownOption EXIT 2 STDERR "unknown option '--bogus'"
  ARGS synth --bogus --preset fig2 -o "${cli_dir}/none.vti")
deformview_cli_test(SynthUnknownExtension EXIT 2 STDERR "'${cli_dir}/fig2.png': unknown extension"
  ARGS synth --preset fig2 -o "${cli_dir}/fig2.png")
deformview_cli_test(SynthUnwritable EXIT 2 STDERR "'${cli_dir}/no/such/directory/fig2.vti'"
  ARGS synth --preset fig2 -o "${cli_dir}/no/such/directory/fig2.vti")
