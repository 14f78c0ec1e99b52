# Where ParaView's CMake package is, and its version, found without loading
# it (the plugin's build must put stand-ins in place first), and where its
# Python modules are. Included by the plugin's build and by the tests that
# load the plugin. Sets
#   deformcast_paraview_cmake_dir    the folder of paraview-config.cmake, or
#                                    ...-NOTFOUND without ParaView
#   deformcast_paraview_version      MAJOR.MINOR (5.11, 5.13, 6.1): paraview-
#                                    MAJOR.MINOR names ParaView's library
#                                    folder and the plugin's (PV_PLUGIN_PATH)
#   deformcast_paraview_python_root  the root python3-paraview's files are
#                                    under: DEFORMCAST_PARAVIEW_PYTHON_ROOT
#                                    when set, else /opt/python3-paraview
#                                    where scripts/setup.sh unpacked it (it
#                                    conflicts with python3-vtk9 on Debian
#                                    12 and 13), else empty (installed)
set(deformcast_paraview_candidates)
foreach (prefix IN LISTS ParaView_DIR CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
  file(GLOB found LIST_DIRECTORIES true
    "${prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*"
    "${prefix}/lib/cmake/paraview-*")
  list(APPEND deformcast_paraview_candidates ${found})
endforeach ()
find_path(deformcast_paraview_cmake_dir paraview-config.cmake
  HINTS "${ParaView_DIR}" ${deformcast_paraview_candidates} NO_DEFAULT_PATH)
set(deformcast_paraview_version "")
if (deformcast_paraview_cmake_dir)
  file(STRINGS "${deformcast_paraview_cmake_dir}/paraview-config-version.cmake" version_line
    REGEX "^set\\(PACKAGE_VERSION \"")
  string(REGEX REPLACE "^set\\(PACKAGE_VERSION \"([0-9]+\\.[0-9]+).*" "\\1"
    deformcast_paraview_version "${version_line}")
endif ()

set(DEFORMCAST_PARAVIEW_PYTHON_ROOT "" CACHE PATH
  "Where python3-paraview is unpacked; empty: /opt/python3-paraview where scripts/setup.sh unpacked it, else the installed package")
set(deformcast_paraview_python_root "${DEFORMCAST_PARAVIEW_PYTHON_ROOT}")
if (NOT deformcast_paraview_python_root AND
    EXISTS "/opt/python3-paraview/usr/lib/python3/dist-packages/paraview")
  set(deformcast_paraview_python_root "/opt/python3-paraview")
endif ()
