cmake_minimum_required(VERSION 3.16)

# The version lives in VERSION alone; the plugin reads it too. C is enabled
# because Debian's VTK 9.1 config resolves VTK::mpi through FindMPI, which
# needs MPI::MPI_C.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" deformcast_version LIMIT_COUNT 1)
project(DeformCast VERSION ${deformcast_version} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build DeformCast as a shared library" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything this project
# compiles (scripts/sanitize.sh builds and tests with it); tests then carry
# the label "sanitized" too.
option(DEFORMCAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if (DEFORMCAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()
# libFuzzer targets for the file readers (Testing/Fuzz, clang only;
# scripts/fuzz.sh builds and runs them): everything this project compiles
# gets the fuzzer's coverage and AddressSanitizer and UBSan.
option(DEFORMCAST_FUZZ "Build the libFuzzer targets (clang)" OFF)
if (DEFORMCAST_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
include(CTest)

set(deformcast_vtk_components
  CommonColor CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc
  CommonSystem CommonTransforms FiltersCore FiltersGeneral FiltersSources IOImage IOXML
  ImagingCore InteractionStyle RenderingAnnotation RenderingCore RenderingFreeType
  RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 hdf5 metaio)
# The slice view's (Module/CMakeLists.txt): every system VTK has them, the
# VTKs ParaView bundles do not.
set(deformcast_optional_vtk_components ImagingStatistics RenderingImage)
# BenchmarkRendering's plot: VTK's charts in an offscreen context view.
set(deformcast_test_vtk_components TestingRendering
  ChartsCore RenderingContext2D RenderingContextOpenGL2 ViewsContext2D)

# import deformcast from Debian's python3 with python3-vtk9 (Wrapping/Python).
option(DEFORMCAST_WRAP_PYTHON "Wrap the module for VTK's Python as the package deformcast" ON)
if (DEFORMCAST_WRAP_PYTHON)
  list(APPEND deformcast_vtk_components Python WrappingPythonCore)
endif ()
if (BUILD_TESTING)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    ${deformcast_vtk_components} ${deformcast_test_vtk_components}
    OPTIONAL_COMPONENTS ${deformcast_optional_vtk_components})
else ()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${deformcast_vtk_components}
    OPTIONAL_COMPONENTS ${deformcast_optional_vtk_components})
endif ()

set(deformcast_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/DeformCast")

# VTK builds a module from the directory that holds its vtk.module file;
# Module/vtk.module is a link to the root one so that directory is Module/.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module"
  REQUEST_MODULES   DeformCast::DeformCast
  PROVIDES_MODULES  deformcast_modules
  ENABLE_TESTS      OFF)

vtk_module_build(
  MODULES             ${deformcast_modules}
  PACKAGE             DeformCast
  INSTALL_EXPORT      DeformCast
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/DeformCast"
  CMAKE_DESTINATION   "${deformcast_cmake_destination}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/DeformCast"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/DeformCast"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "${PROJECT_VERSION_MAJOR}"
  ENABLE_WRAPPING     ${DEFORMCAST_WRAP_PYTHON}
  TEST_DIRECTORY_NAME NONE)

# The package an outside project finds with find_package(DeformCast).
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${deformcast_cmake_destination}"
  FILE_NAME         "DeformCast-vtk-module-find-packages.cmake"
  MODULES           ${deformcast_modules})
include(CMakePackageConfigHelpers)
configure_package_config_file(Module/DeformCastConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/DeformCastConfig.cmake"
  INSTALL_DESTINATION "${deformcast_cmake_destination}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/DeformCastConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/DeformCastConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/DeformCastConfigVersion.cmake"
  DESTINATION "${deformcast_cmake_destination}")

if (DEFORMCAST_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()

add_subdirectory(Examples/deformcast)
add_subdirectory(Examples/Explore)
add_subdirectory(Examples/brain)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
if (DEFORMCAST_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()
