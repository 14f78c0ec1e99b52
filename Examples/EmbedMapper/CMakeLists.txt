# The smallest outside project: find the installed DeformCast package and
# link its module.
cmake_minimum_required(VERSION 3.16)
project(EmbedMapper C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(DeformCast REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOImage RenderingOpenGL2 RenderingVolumeOpenGL2)

add_executable(EmbedMapper EmbedMapper.cxx)
target_link_libraries(EmbedMapper PRIVATE
  DeformCast::DeformCast VTK::IOImage VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS EmbedMapper MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
