# DeformCast's ParaView plugin (ParaView 5.11 to 6.1): the same module
# sources, built with ParaView's own VTK, and the Deformation Volume
# representation.
#   cmake -S Plugin -B build-paraview -G Ninja && cmake --build build-paraview
cmake_minimum_required(VERSION 3.16)
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../VERSION" deformcast_version LIMIT_COUNT 1)
project(DeformCastParaView VERSION ${deformcast_version} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Debian's paraview-dev config imports ParaView's Python modules and tools,
# which python3-paraview installs; on Debian 12 and 13 that package
# conflicts with python3-vtk9, which libvtk9-dev needs, so dpkg cannot give
# one machine both, and ParaView 5.13 and 6.1 name some modules under other
# file names than Debian ships (the Python incubator's). Building the module
# uses none of them: where an export set's files are missing, stand-in
# targets let the config load.
include("${CMAKE_CURRENT_SOURCE_DIR}/DeformCastParaViewLocation.cmake")
if (NOT deformcast_paraview_cmake_dir)
  message(FATAL_ERROR "ParaView's CMake package (paraview-config.cmake) is not installed: "
    "run scripts/setup.sh, or set ParaView_DIR.")
endif ()
get_filename_component(deformcast_paraview_prefix "${deformcast_paraview_cmake_dir}/../../../.." ABSOLUTE)
file(GLOB_RECURSE targets_files RELATIVE "${deformcast_paraview_cmake_dir}"
  "${deformcast_paraview_cmake_dir}/*-targets.cmake")
foreach (targets_file IN LISTS targets_files)
  string(REGEX REPLACE "-targets\\.cmake$" "" export_set "${targets_file}")
  file(GLOB locations_files "${deformcast_paraview_cmake_dir}/${export_set}-targets-*.cmake")
  set(missing FALSE)
  foreach (locations_file IN LISTS locations_files)
    file(STRINGS "${locations_file}" locations REGEX "IMPORTED_LOCATION_[A-Z]+ ")
    foreach (location IN LISTS locations)
      string(REGEX REPLACE ".*\"\\\${_IMPORT_PREFIX}(.*)\"" "\\1" location "${location}")
      if (NOT EXISTS "${deformcast_paraview_prefix}${location}")
        set(missing TRUE)
      endif ()
    endforeach ()
  endforeach ()
  if (missing)
    file(STRINGS "${deformcast_paraview_cmake_dir}/${targets_file}" expected
      REGEX "^foreach\\(_cmake_expected_target IN ITEMS")
    string(REGEX REPLACE "^foreach\\(_cmake_expected_target IN ITEMS (.*)\\)$" "\\1" expected "${expected}")
    separate_arguments(expected)
    foreach (target IN LISTS expected)
      add_library("${target}" INTERFACE IMPORTED)
    endforeach ()
    message(STATUS "ParaView's ${export_set} files are not installed: using stand-in targets")
  endif ()
endforeach ()

# ParaView's VTK::Python names Python3::Module, which the plugin's link
# line reaches through ParaView's modules.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
# ParaView's config points VTK_DIR at its own VTK: on Debian 12 the one it
# bundles (9.2), never the system's 9.1; on Debian 13 and forky the system's.
# ParaView 5.13's VTK links its hdf5 and netcdf modules to the system's
# hdf5::hdf5 and NetCDF::NetCDF, which only asking for those components
# finds.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc CommonSystem
  CommonTransforms IOImage IOXML ImagingCore RenderingCore RenderingOpenGL2
  RenderingVolume RenderingVolumeOpenGL2 metaio
  OPTIONAL_COMPONENTS hdf5 netcdf)

# The server-manager wrapping reads the class hierarchies of the modules the
# plugin's modules depend on, directly or not, which python3-paraview
# installs too. Where scripts/setup.sh had to unpack that package (dpkg
# cannot install it, as above), a missing hierarchy file is taken from there
# (deformcast_paraview_python_root). Modules the plugin does not reach are
# left alone (ParaView 6.1's VTK::RenderingQt ships none).
set(deformcast_wrapped_depends)
foreach (module_file IN ITEMS "${CMAKE_CURRENT_SOURCE_DIR}/../vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module")
  file(STRINGS "${module_file}" depends REGEX "^  (VTK|ParaView)::")
  string(STRIP "${depends}" depends)
  string(REGEX REPLACE ";  " ";" depends "${depends}")
  list(APPEND deformcast_wrapped_depends ${depends})
endforeach ()
set(deformcast_reached)
while (deformcast_wrapped_depends)
  list(POP_FRONT deformcast_wrapped_depends module)
  if (NOT TARGET "${module}" OR module IN_LIST deformcast_reached)
    continue ()
  endif ()
  list(APPEND deformcast_reached "${module}")
  foreach (kind IN ITEMS depends private_depends optional_depends)
    get_property(next TARGET "${module}" PROPERTY "INTERFACE_vtk_module_${kind}")
    list(APPEND deformcast_wrapped_depends ${next})
  endforeach ()
endwhile ()
foreach (target IN LISTS deformcast_reached)
  get_property(hierarchy TARGET "${target}" PROPERTY INTERFACE_vtk_module_hierarchy)
  if (hierarchy AND NOT EXISTS "${hierarchy}")
    string(REPLACE "${deformcast_paraview_prefix}" "${deformcast_paraview_python_root}/usr"
      unpacked "${hierarchy}")
    if (NOT EXISTS "${unpacked}")
      message(FATAL_ERROR "${target}'s class hierarchy is neither at ${hierarchy} nor at "
        "${unpacked}: run scripts/setup.sh, which installs or unpacks python3-paraview.")
    endif ()
    set_property(TARGET "${target}" PROPERTY INTERFACE_vtk_module_hierarchy "${unpacked}")
  endif ()
endforeach ()

# The plugin, DeformCastPlugin.so, in build/lib/paraview-X.Y/plugins/DeformCastPlugin
# and PREFIX/lib/paraview-X.Y/plugins/DeformCastPlugin after cmake --install
# (X.Y is ParaView's version, as in its own library folder): the folder
# PV_PLUGIN_PATH names.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/DeformCastPlugin/paraview.plugin"
  PROVIDES_PLUGINS  deformcast_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS              ${deformcast_plugins}
  LIBRARY_SUBDIRECTORY "paraview-${deformcast_paraview_version}/plugins"
  TARGET               DeformCastPlugins)
