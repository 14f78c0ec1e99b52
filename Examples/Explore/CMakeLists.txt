add_executable(Explore Explore.cxx)
target_link_libraries(Explore PRIVATE
  DeformCast::DeformCast
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::CommonSystem
  VTK::IOImage VTK::InteractionStyle VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS Explore MODULES
  VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
