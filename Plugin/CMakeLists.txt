# DeformCast against ParaView 5.11: the same module sources, built with
# ParaView's bundled VTK 9.2 (the ParaView plugin builds on this).
#   cmake -S Plugin -B build-paraview -G Ninja && cmake --build build-paraview
cmake_minimum_required(VERSION 3.16)
project(DeformCastParaView VERSION 0.1.0 LANGUAGES C CXX)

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
# which python3-paraview installs; that package conflicts with python3-vtk9,
# which libvtk9-dev needs, so dpkg cannot give one machine both. Building
# the module uses neither: where an export set's files are missing, stand-in
# targets let the config load.
find_path(deformcast_paraview_cmake_dir paraview-config.cmake
  PATH_SUFFIXES lib/x86_64-linux-gnu/cmake/paraview-5.11 lib/cmake/paraview-5.11
  HINTS "${ParaView_DIR}")
get_filename_component(deformcast_paraview_prefix "${deformcast_paraview_cmake_dir}/../../../.." ABSOLUTE)
foreach (export_set IN ITEMS vtk/VTKPython ParaViewPython ParaViewTools)
  set(targets_file "${deformcast_paraview_cmake_dir}/${export_set}-targets.cmake")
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
    file(STRINGS "${targets_file}" expected REGEX "^foreach\\(_cmake_expected_target IN ITEMS")
    string(REGEX REPLACE "^foreach\\(_cmake_expected_target IN ITEMS (.*)\\)$" "\\1" expected "${expected}")
    separate_arguments(expected)
    foreach (target IN LISTS expected)
      add_library("${target}" INTERFACE IMPORTED)
    endforeach ()
    message(STATUS "ParaView's ${export_set} files are not installed: using stand-in targets")
  endif ()
endforeach ()

find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc CommonSystem
  CommonTransforms IOImage IOXML ImagingCore RenderingCore RenderingOpenGL2
  RenderingVolume RenderingVolumeOpenGL2 metaio opengl)

# The module lives in the repository's Module/ (see the root CMakeLists.txt
# for why Module/vtk.module is a link).
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/../Module/vtk.module"
  REQUEST_MODULES   DeformCast::DeformCast
  PROVIDES_MODULES  deformcast_modules
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES             ${deformcast_modules}
  PACKAGE             DeformCast
  ENABLE_WRAPPING     OFF
  TEST_DIRECTORY_NAME NONE)
