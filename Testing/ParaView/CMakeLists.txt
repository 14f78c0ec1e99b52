# The ParaView plugin, through pvbatch (label slow: they need the plugin,
# which ParaViewPluginBuild in OutsideBuilds/ builds against the installed
# ParaView, 5.11 to 6.1). pvbatch runs with python3-paraview, unpacked by
# scripts/setup.sh where it conflicts with python3-vtk9 in dpkg; the render
# tests need X, which the test command's xvfb-run gives.
find_program(DEFORMCAST_PVBATCH pvbatch)
find_program(DEFORMCAST_MPIEXEC NAMES mpiexec mpirun)
set(deformcast_pvbatch_pythonpath
  "${CMAKE_CURRENT_SOURCE_DIR}:${deformcast_paraview_python_root}/usr/lib/python3/dist-packages")
set(deformcast_plugin
  "${deformcast_paraview_build}/lib/paraview-${deformcast_paraview_version}/plugins/DeformCastPlugin/DeformCastPlugin.so")
set(deformcast_pvbatch_environment
  "PYTHONPATH=${deformcast_pvbatch_pythonpath}"
  "DEFORMCAST_PLUGIN=${deformcast_plugin}"
  "DEFORMCAST_PLUGIN_XML=${PROJECT_SOURCE_DIR}/Plugin/DeformCastPlugin/DeformCast.xml")
set(deformcast_mpiexec
  "${DEFORMCAST_MPIEXEC}" --allow-run-as-root --oversubscribe -n 2
  -x DISPLAY -x PYTHONPATH -x DEFORMCAST_PLUGIN)

function (deformcast_add_pvbatch_test name)
  add_test(NAME "${name}" COMMAND ${ARGN})
  set_tests_properties("${name}" PROPERTIES
    LABELS "slow"
    TIMEOUT 600
    FIXTURES_REQUIRED deformcast_paraview_plugin
    # One ParaView at a time on the X server: a rank whose display
    # connection is refused aborts and leaves its MPI partner waiting.
    RESOURCE_LOCK deformcast_pvbatch_display
    ENVIRONMENT "${deformcast_pvbatch_environment}"
    # ParaView reports a bad property or a failed render on stderr and
    # goes on: any error fails the test.
    FAIL_REGULAR_EXPRESSION "ERROR|ERR\\||Traceback")
endfunction ()

set(render "${CMAKE_CURRENT_SOURCE_DIR}/PluginRender.py")
deformcast_add_pvbatch_test(PluginRender "${DEFORMCAST_PVBATCH}" "${render}" context
  "${deformcast_test_output_dir}/PluginRender.png" "${deformcast_baseline_dir}/PluginRender.png" 10)
deformcast_add_pvbatch_test(PluginRenderFocus "${DEFORMCAST_PVBATCH}" "${render}" focus
  "${deformcast_test_output_dir}/PluginRenderFocus.png"
  "${deformcast_baseline_dir}/PluginRenderFocus.png" 10)
# Two ranks, each its half of the volume, composited in order: the
# one-rank image but at the seam (the README's ParaView section says why).
deformcast_add_pvbatch_test(PluginRenderMPI ${deformcast_mpiexec} "${DEFORMCAST_PVBATCH}"
  "${render}" focus "${deformcast_test_output_dir}/PluginRenderMPI.png"
  "${deformcast_baseline_dir}/PluginRenderFocus.png" 40)
# Its two ranks open two displays at once: nothing else runs beside it.
set_tests_properties(PluginRenderMPI PROPERTIES RUN_SERIAL TRUE)

# The scalar context, the morph, the overlay and the smear, one rank (the
# baselines) and two: the two-rank images differ only as the seam allows
# (PluginRenderContext.py and the README's ParaView section say how much).
set(render_context "${CMAKE_CURRENT_SOURCE_DIR}/PluginRenderContext.py")
deformcast_add_pvbatch_test(PluginRenderContext "${DEFORMCAST_PVBATCH}" "${render_context}"
  "${deformcast_test_output_dir}/PluginContext" "${deformcast_baseline_dir}" 10 0.005)
deformcast_add_pvbatch_test(PluginRenderContextMPI ${deformcast_mpiexec} "${DEFORMCAST_PVBATCH}"
  "${render_context}" "${deformcast_test_output_dir}/PluginContextMPI"
  "${deformcast_baseline_dir}" 40 0.02)
set_tests_properties(PluginRenderContextMPI PROPERTIES RUN_SERIAL TRUE)

# File > Open of DeformCast's fields and transforms, and a transform drawn
# exactly, one rank and two. The elastix chain is committed (an affine and a
# B-spline registering the phantom pair of TestTransformsAgainstElastix,
# with elastix 5.0.1): each release's elastix registers the pair otherwise.
set(readers "${CMAKE_CURRENT_SOURCE_DIR}/PluginReaders.py")
set(readers_data "${PROJECT_SOURCE_DIR}/Testing/Data/Transforms/ants"
  "${PROJECT_SOURCE_DIR}/Testing/Data/Transforms/elastix/TransformParameters.1.txt")
deformcast_add_pvbatch_test(PluginReaders "${DEFORMCAST_PVBATCH}" "${readers}" ${readers_data}
  "${deformcast_test_output_dir}/PluginReaders" "${deformcast_baseline_dir}/PluginReaders.png" 10)
deformcast_add_pvbatch_test(PluginReadersMPI ${deformcast_mpiexec} "${DEFORMCAST_PVBATCH}"
  "${readers}" ${readers_data} "${deformcast_test_output_dir}/PluginReadersMPI"
  "${deformcast_baseline_dir}/PluginReaders.png" 40)
set_tests_properties(PluginReadersMPI PROPERTIES RUN_SERIAL TRUE)

# An anatomy and the elastix chain, each on its own grid, drawn together by
# DeformCast Anatomy And Field without a resampling step: one rank (the
# baseline) and two, each its slab of the boxes' union; the anatomy
# flipped (a direction matrix) gives the same picture at one rank and two.
# Two ranks' compositing alone moves about 1% of the pixels by more than 8
# (a pair drawn by one rank of two differed as much as the split one),
# hence their looser thresholds.
set(pair "${CMAKE_CURRENT_SOURCE_DIR}/PluginPair.py")
set(pair_chain "${PROJECT_SOURCE_DIR}/Testing/Data/Transforms/elastix/TransformParameters.1.txt")
deformcast_add_pvbatch_test(PluginPair "${DEFORMCAST_PVBATCH}" "${pair}" "${pair_chain}"
  axis-aligned "${deformcast_test_output_dir}/PluginPair" "${deformcast_baseline_dir}/PluginPair.png"
  10 0.005)
deformcast_add_pvbatch_test(PluginPairMPI ${deformcast_mpiexec} "${DEFORMCAST_PVBATCH}" "${pair}"
  "${pair_chain}" axis-aligned "${deformcast_test_output_dir}/PluginPairMPI"
  "${deformcast_baseline_dir}/PluginPair.png" 40 0.02)
deformcast_add_pvbatch_test(PluginPairFlipped "${DEFORMCAST_PVBATCH}" "${pair}" "${pair_chain}"
  flipped "${deformcast_test_output_dir}/PluginPairFlipped"
  "${deformcast_baseline_dir}/PluginPair.png" 10 0.005)
deformcast_add_pvbatch_test(PluginPairFlippedMPI ${deformcast_mpiexec} "${DEFORMCAST_PVBATCH}"
  "${pair}" "${pair_chain}" flipped "${deformcast_test_output_dir}/PluginPairFlippedMPI"
  "${deformcast_baseline_dir}/PluginPair.png" 40 0.02)
set_tests_properties(PluginPairMPI PluginPairFlippedMPI PROPERTIES RUN_SERIAL TRUE)

# A field with a flipping direction matrix draws the axis-aligned field's
# picture (the baseline), at one rank and two: distributed, the
# representation undoes the flip, which VTK's cropping to the piece cannot
# take.
set(flipped "${CMAKE_CURRENT_SOURCE_DIR}/PluginFlippedField.py")
set(flipped_baseline "${deformcast_baseline_dir}/PluginFlippedField.png")
deformcast_add_pvbatch_test(PluginFlippedField "${DEFORMCAST_PVBATCH}" "${flipped}" axis-aligned
  "${deformcast_test_output_dir}/PluginFlippedField" "${flipped_baseline}" 10 0.005)
deformcast_add_pvbatch_test(PluginFlippedFieldFlipped "${DEFORMCAST_PVBATCH}" "${flipped}" flipped
  "${deformcast_test_output_dir}/PluginFlippedFieldFlipped" "${flipped_baseline}" 10 0.005)
deformcast_add_pvbatch_test(PluginFlippedFieldMPI ${deformcast_mpiexec} "${DEFORMCAST_PVBATCH}"
  "${flipped}" flipped "${deformcast_test_output_dir}/PluginFlippedFieldMPI" "${flipped_baseline}"
  40 0.02)
set_tests_properties(PluginFlippedFieldMPI PROPERTIES RUN_SERIAL TRUE)

# User cropping, as each ParaView release reads its properties, one rank
# and two (where the representation crops the rays to the piece itself).
set(cropping "${CMAKE_CURRENT_SOURCE_DIR}/PluginCropping.py")
deformcast_add_pvbatch_test(PluginCropping "${DEFORMCAST_PVBATCH}" "${cropping}"
  "${deformcast_test_output_dir}/PluginCropping")
deformcast_add_pvbatch_test(PluginCroppingMPI ${deformcast_mpiexec} "${DEFORMCAST_PVBATCH}"
  "${cropping}" "${deformcast_test_output_dir}/PluginCroppingMPI")
set_tests_properties(PluginCroppingMPI PROPERTIES RUN_SERIAL TRUE)

# Interactive renders make the property Interacting, still ones not.
deformcast_add_pvbatch_test(PluginInteraction "${DEFORMCAST_PVBATCH}"
  "${CMAKE_CURRENT_SOURCE_DIR}/PluginInteraction.py")

deformcast_add_pvbatch_test(PluginProperties "${DEFORMCAST_PVBATCH}"
  "${CMAKE_CURRENT_SOURCE_DIR}/PluginProperties.py"
  "${deformcast_test_output_dir}/PluginProperties.png")

# pvpython (from python3-paraview, unpacked beside pvbatch's modules).
deformcast_add_pvbatch_test(PluginPvpython
  "${deformcast_paraview_python_root}/usr/bin/pvpython" "${CMAKE_CURRENT_SOURCE_DIR}/PluginPvpython.py")
# The README's slice view from ParaView's own filters (Examples/ParaView).
deformcast_add_pvbatch_test(PluginSliceView
  "${deformcast_paraview_python_root}/usr/bin/pvpython" "${CMAKE_CURRENT_SOURCE_DIR}/PluginSliceView.py"
  "${deformcast_test_output_dir}/PluginSliceView.png" "${deformcast_baseline_dir}/PluginSliceView.png" 10)

# The plugin's measures, one rank and two, against the module's filter
# through the deformcast Python package.
foreach (ranks IN ITEMS 1 2)
  set(name PluginMeasures)
  if (ranks GREATER 1)
    set(name PluginMeasuresMPI)
  endif ()
  deformcast_add_pvbatch_test(${name} "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/CompareMeasures.py" --ranks ${ranks}
    --mpiexec "${DEFORMCAST_MPIEXEC}" "${DEFORMCAST_PVBATCH}"
    "${deformcast_test_output_dir}/${name}")
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${deformcast_python_path};PVBATCH_PYTHONPATH=${deformcast_pvbatch_pythonpath};DEFORMCAST_PLUGIN=${deformcast_plugin}")
endforeach ()

# The plugin's Deformation Statistics, one rank and two, against the numpy
# implementation of the definitions (Testing/Python): the numbers are the
# whole field's on every rank count, the table reaches the client once, and
# a spreadsheet view shows its rows once.
set(statistics "${CMAKE_CURRENT_SOURCE_DIR}/PluginStatistics.py")
deformcast_add_pvbatch_test(PluginStatistics "${DEFORMCAST_PVBATCH}" "${statistics}"
  "${deformcast_test_output_dir}/PluginStatistics")
deformcast_add_pvbatch_test(PluginStatisticsMPI ${deformcast_mpiexec} "${DEFORMCAST_PVBATCH}"
  "${statistics}" "${deformcast_test_output_dir}/PluginStatisticsMPI")

# The GUI: the plugin's panels are built from its XML.
find_program(DEFORMCAST_PARAVIEW paraview)
add_test(NAME PluginGui
  COMMAND "${CMAKE_COMMAND}" -DPARAVIEW=${DEFORMCAST_PARAVIEW}
    -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/PluginGui.py
    -DMARK=${deformcast_test_output_dir}/PluginGui.mark
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGui.cmake")
# Qt's window needs X whatever VTK can do without it (label x11).
set_tests_properties(PluginGui PROPERTIES
  LABELS "slow;x11" TIMEOUT 600
  FIXTURES_REQUIRED deformcast_paraview_plugin
  RESOURCE_LOCK deformcast_pvbatch_display
  ENVIRONMENT "${deformcast_pvbatch_environment}")

# The installed plugin: its folder is what PV_PLUGIN_PATH names.
add_test(NAME PluginInstallTree
  COMMAND "${CMAKE_COMMAND}" -DBUILD=${deformcast_paraview_build}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/plugin-prefix -DPVBATCH=${DEFORMCAST_PVBATCH}
    -DPARAVIEW_VERSION=${deformcast_paraview_version}
    -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/PluginAutoload.py
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunInstalledPlugin.cmake")
set_tests_properties(PluginInstallTree PROPERTIES
  LABELS "slow" TIMEOUT 600
  FIXTURES_REQUIRED deformcast_paraview_plugin
  ENVIRONMENT "PYTHONPATH=${deformcast_pvbatch_pythonpath}"
  FAIL_REGULAR_EXPRESSION "ERROR|ERR\\||Traceback")

deformcast_finish_test_folder(NO_SANITIZER)
