cmake_minimum_required(VERSION 3.16)

# C is enabled because Debian's VTK 9.1 config resolves VTK::mpi through
# FindMPI, which needs MPI::MPI_C.
project(DeformView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build DeformView as a shared library" ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
include(CTest)

set(deformview_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc
  CommonSystem CommonTransforms IOImage IOXML ImagingCore InteractionStyle
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 opengl)
set(deformview_test_vtk_components FiltersGeneral FiltersSources TestingRendering)
if (BUILD_TESTING)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    ${deformview_vtk_components} ${deformview_test_vtk_components})
else ()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${deformview_vtk_components})
endif ()

set(deformview_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/DeformView")

# VTK builds a module from the directory that holds its vtk.module file;
# Module/vtk.module is a link to the root one so that directory is Module/.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module"
  REQUEST_MODULES   DeformView::DeformView
  PROVIDES_MODULES  deformview_modules
  ENABLE_TESTS      OFF)

vtk_module_build(
  MODULES             ${deformview_modules}
  PACKAGE             DeformView
  INSTALL_EXPORT      DeformView
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/DeformView"
  CMAKE_DESTINATION   "${deformview_cmake_destination}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/DeformView"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/DeformView"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "${PROJECT_VERSION_MAJOR}"
  ENABLE_WRAPPING     OFF
  TEST_DIRECTORY_NAME NONE)

# The package an outside project finds with find_package(DeformView).
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${deformview_cmake_destination}"
  FILE_NAME         "DeformView-vtk-module-find-packages.cmake"
  MODULES           ${deformview_modules})
include(CMakePackageConfigHelpers)
configure_package_config_file(Module/DeformViewConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/DeformViewConfig.cmake"
  INSTALL_DESTINATION "${deformview_cmake_destination}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/DeformViewConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/DeformViewConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/DeformViewConfigVersion.cmake"
  DESTINATION "${deformview_cmake_destination}")

add_subdirectory(Examples/deformview)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
