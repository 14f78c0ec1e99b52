# Benchmarks: separate programs that print tables, built with the tests and
# run by hand from build/bin; never ctest tests, never timed assertions
# (timings on a shared machine are not assertions).

add_executable(BenchmarkMeasures BenchmarkMeasures.cxx)
target_link_libraries(BenchmarkMeasures PRIVATE
  DeformCast::DeformCast
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersGeneral)

# The one-shot command against its first-touch page faults and plastimatch.
add_executable(BenchmarkMeasuresOneShot BenchmarkMeasuresOneShot.cxx)
target_link_libraries(BenchmarkMeasuresOneShot PRIVATE
  DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)

add_executable(BenchmarkFocusFrameTime BenchmarkFocusFrameTime.cxx)
target_link_libraries(BenchmarkFocusFrameTime PRIVATE
  DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkFocusFrameTime MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# A transform drawn exactly against its dense field (the brain example's chain).
add_executable(BenchmarkExactTransform BenchmarkExactTransform.cxx)
target_link_libraries(BenchmarkExactTransform PRIVATE
  DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::ChartsCore VTK::IOImage VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS BenchmarkExactTransform MODULES VTK::RenderingContextOpenGL2
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# The GPU alternative for the Gaussian measure texture links the headless
# context of the GLSL harness only (OSMesa or EGL).
add_executable(deformcast-gaussian-gpu GaussianMeasuresGpu.cxx)
target_link_libraries(deformcast-gaussian-gpu PRIVATE ${deformcast_headless_context})
add_executable(BenchmarkGaussianMeasures BenchmarkGaussianMeasures.cxx)
target_link_libraries(BenchmarkGaussianMeasures PRIVATE
  DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem)

# Reading a brain-sized field from MetaImage (through VTK's MetaIO).
add_executable(BenchmarkMetaImageRead BenchmarkMetaImageRead.cxx)
target_link_libraries(BenchmarkMetaImageRead PRIVATE
  DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::IOCore)

# Soak: 1000 frames with a parameter changed every frame; RSS and texture memory.
add_executable(SoakRender SoakRender.cxx)
target_link_libraries(SoakRender PRIVATE
  DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS SoakRender MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# Every mode against plain VTK on fig2, knee and brain, run time against
# error, item 4's targets; the plot through VTK's charts.
add_executable(BenchmarkRendering BenchmarkRendering.cxx BenchmarkRenderingScenes.h)
target_link_libraries(BenchmarkRendering PRIVATE
  DeformCast::DeformCast VTK::ChartsCore VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::IOImage VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS BenchmarkRendering MODULES
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)

# From a change of h or sigma to the next frame at 181 x 217 x 181, split.
add_executable(BenchmarkScaleChange BenchmarkScaleChange.cxx BenchmarkRenderingScenes.h)
target_link_libraries(BenchmarkScaleChange PRIVATE
  DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkScaleChange MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
