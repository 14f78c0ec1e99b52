# Examples/brain end to end at 2 mm (included by CMakeLists.txt): Colin27
# warped by the known field, registered by elastix (about half a minute on
# an idle machine), the field rendered; brain.sh --check holds the probe's
# growth at every blob's centre to the truth's sign and the rendered
# features to the truth's.
add_test(NAME Examples.BrainPipeline
  COMMAND bash "${PROJECT_SOURCE_DIR}/Examples/brain/brain.sh" --spacing 2
    --out "${deformcast_test_output_dir}/brain" --bin "$<TARGET_FILE_DIR:deformcast>" --check)
set_tests_properties(Examples.BrainPipeline PROPERTIES LABELS "slow" TIMEOUT 1800)
