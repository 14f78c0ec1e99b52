# Stand-alone generator of ITK transform files plus ITK-computed reference
# values, used to cross-check DeformCast's ITK transform readers.  Not part of
# the DeformCast build; configure it on its own against an installed ITK 5.x:
#   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
#   cmake --build build && build/ItkTransformReference OUTDIR
cmake_minimum_required(VERSION 3.16)
project(ItkTransformReference CXX)

# Debian's ITK (system HDF5) runs find_package(HDF5 COMPONENTS CXX C) from
# ITKHDF5.cmake, whose C try_compile fails unless C is enabled.
enable_language(C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(ITK REQUIRED COMPONENTS
  ITKCommon
  ITKTransform
  ITKIOTransformBase
  ITKIOTransformInsightLegacy
  ITKIOTransformHDF5
  ITKIOTransformMatlab
  ITKDisplacementField
  ITKImageFunction)
include(${ITK_USE_FILE})

add_executable(ItkTransformReference ItkTransformReference.cxx)
target_link_libraries(ItkTransformReference PRIVATE ${ITK_LIBRARIES})
# Warnings are for this file, not for whatever a newer compiler finds in ITK.
target_include_directories(ItkTransformReference SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(ItkTransformReference PRIVATE -Wall -Wextra)
endif()
