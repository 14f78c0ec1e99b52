# Fuzz targets for the MetaImage and NIfTI header checks and the transform
# files' parsers (libFuzzer, clang only): configured with DEFORMCAST_FUZZ=ON,
# which also builds the library with the fuzzer's coverage and
# AddressSanitizer and UBSan. Not ctest tests: scripts/fuzz.sh runs them for
# a bounded time on corpus/.
function (deformcast_add_fuzz_target format source)
  add_executable(deformcast-fuzz-${format} ${source})
  target_compile_definitions(deformcast-fuzz-${format} PRIVATE
    "DEFORMCAST_FUZZ_EXTENSION=\".${format}\"")
  target_compile_options(deformcast-fuzz-${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(deformcast-fuzz-${format} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(deformcast-fuzz-${format} PRIVATE
    DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms)
endfunction ()

foreach (format IN ITEMS mha nii)
  deformcast_add_fuzz_target(${format} FuzzReader.cxx)
endforeach ()

# elastix parameter files, ITK text, HDF5 and MATLAB transform files.
foreach (format IN ITEMS txt tfm h5 mat)
  deformcast_add_fuzz_target(${format} FuzzTransformReader.cxx)
endforeach ()
