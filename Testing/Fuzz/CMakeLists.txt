# Fuzz targets for the MetaImage and NIfTI header checks and the transform
# files' parsers (libFuzzer, clang only): configured with DEFORMCAST_FUZZ=ON,
# which also builds the library with the fuzzer's coverage and
# AddressSanitizer and UBSan. Not ctest tests: scripts/fuzz.sh runs them for
# a bounded time on corpus/.
foreach (format IN ITEMS mha nii)
  add_executable(deformcast-fuzz-${format} FuzzReader.cxx)
  target_compile_definitions(deformcast-fuzz-${format} PRIVATE
    "DEFORMCAST_FUZZ_EXTENSION=\".${format}\"")
  target_compile_options(deformcast-fuzz-${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(deformcast-fuzz-${format} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(deformcast-fuzz-${format} PRIVATE
    DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel)
endforeach ()

# elastix parameter files, ITK text, HDF5 and MATLAB transform files.
foreach (format IN ITEMS txt tfm h5 mat)
  add_executable(deformcast-fuzz-${format} FuzzTransformReader.cxx)
  target_compile_definitions(deformcast-fuzz-${format} PRIVATE
    "DEFORMCAST_FUZZ_EXTENSION=\".${format}\"")
  target_compile_options(deformcast-fuzz-${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(deformcast-fuzz-${format} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(deformcast-fuzz-${format} PRIVATE
    DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms)
endforeach ()
