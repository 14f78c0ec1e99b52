# Builds outside this tree.
#
# An outside project finds the installed package and links it: install this
# build into a scratch prefix, then configure, build and run
# Examples/EmbedMapper against that prefix alone.
add_test(NAME InstallConsumer
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DCONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/Examples/EmbedMapper
    -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildConsumer.cmake")
set_tests_properties(InstallConsumer PROPERTIES LABELS "slow" TIMEOUT 900)

# The same module sources compile against ParaView 5.11's VTK 9.2, as the
# ParaView plugin needs.
add_test(NAME ParaViewModuleBuild
  COMMAND "${CMAKE_COMMAND}"
    -DSOURCE=${PROJECT_SOURCE_DIR}/Plugin
    -DBUILD=${CMAKE_CURRENT_BINARY_DIR}/paraview
    -DGENERATOR=${CMAKE_GENERATOR}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildParaViewModule.cmake")
set_tests_properties(ParaViewModuleBuild PROPERTIES LABELS "slow" TIMEOUT 1800)

deformcast_label_sanitized_tests()
