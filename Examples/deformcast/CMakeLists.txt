add_executable(deformcast
  deformcast.cxx
  CommandLine.cxx
  MeasuresCommand.cxx
  ProbeCommand.cxx
  RenderCommand.cxx
  SynthCommand.cxx)
target_link_libraries(deformcast PRIVATE
  DeformCast::DeformCast
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS deformcast MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
install(TARGETS deformcast RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
