add_executable(deformcast
  deformcast.cxx
  CameraOptions.cxx
  ColourLegend.cxx
  CommandLine.cxx
  FocusThreshold.cxx
  MeasuresCommand.cxx
  OutputSequence.cxx
  ProbeCommand.cxx
  ProgressBar.cxx
  RenderCommand.cxx
  SceneInputs.cxx
  SliceCommand.cxx
  StatsCommand.cxx
  SynthCommand.cxx
  TissueMask.cxx
  TransformInputs.cxx
  VersionCommand.cxx)
find_package(Threads REQUIRED)
target_link_libraries(deformcast PRIVATE
  DeformCast::DeformCast
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore
  VTK::RenderingAnnotation VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle Threads::Threads)
vtk_module_autoinit(TARGETS deformcast MODULES
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle)
install(TARGETS deformcast RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
