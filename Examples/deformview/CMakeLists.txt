add_executable(deformview
  deformview.cxx
  CommandLine.cxx
  MeasuresCommand.cxx
  RenderCommand.cxx
  SynthCommand.cxx)
target_link_libraries(deformview PRIVATE
  DeformView::DeformView
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS deformview MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
install(TARGETS deformview RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
