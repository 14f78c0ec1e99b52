# Benchmarks: separate programs that print tables; never tests, never timed
# assertions. Run them by hand from build/bin.

add_executable(DeformViewBenchmarkFocusFrameTime BenchmarkFocusFrameTime.cxx)
target_link_libraries(DeformViewBenchmarkFocusFrameTime PRIVATE
  DeformView::DeformView VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS DeformViewBenchmarkFocusFrameTime MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# The GPU alternative for the Gaussian measure texture links OSMesa only.
add_executable(deformview-gaussian-gpu GaussianMeasuresGpu.cxx)
target_include_directories(deformview-gaussian-gpu PRIVATE "${OSMESA_INCLUDE_DIR}")
target_link_libraries(deformview-gaussian-gpu PRIVATE "${OSMESA_LIBRARY}")
add_executable(DeformViewBenchmarkGaussianMeasures BenchmarkGaussianMeasures.cxx)
target_link_libraries(DeformViewBenchmarkGaussianMeasures PRIVATE
  DeformView::DeformView VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem)
