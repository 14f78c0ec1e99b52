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
set_tests_properties(InstallConsumer PROPERTIES LABELS "slow" TIMEOUT 900
  FIXTURES_SETUP deformcast_install_prefix)

# The ParaView plugin, built against the installed ParaView and its VTK
# (5.11 with VTK 9.2, 5.13 with 9.3, 6.1 with 9.6): what the pvbatch tests in
# ParaView/ load.
add_test(NAME ParaViewPluginBuild
  COMMAND "${CMAKE_COMMAND}"
    -DSOURCE=${PROJECT_SOURCE_DIR}/Plugin
    -DBUILD=${deformcast_paraview_build}
    -DGENERATOR=${CMAKE_GENERATOR}
    -DPARAVIEW_PYTHON_ROOT=${deformcast_paraview_python_root}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildParaViewPlugin.cmake")
set_tests_properties(ParaViewPluginBuild PROPERTIES LABELS "slow" TIMEOUT 1800
  FIXTURES_SETUP deformcast_paraview_plugin)

# ITK's transform files with ITK's own points, from a program built against
# this machine's ITK (libinsighttoolkit5-dev, installed by scripts/setup.sh),
# for TestTransformsAgainstItk.
add_test(NAME ItkTransformReference
  COMMAND "${CMAKE_COMMAND}"
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/ItkTransforms
    -DBUILD=${CMAKE_CURRENT_BINARY_DIR}/itk-transforms
    -DOUTPUT=${deformcast_itk_transforms_dir}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildItkTransforms.cmake")
set_tests_properties(ItkTransformReference PROPERTIES LABELS "slow" TIMEOUT 900
  FIXTURES_SETUP itk_transform_reference)

deformcast_finish_test_folder()
