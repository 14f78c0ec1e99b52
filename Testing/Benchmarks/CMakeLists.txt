# Benchmarks: built with the tests, run by hand (never by ctest: timings on a
# shared machine are not assertions).
add_executable(BenchmarkMeasures BenchmarkMeasures.cxx)
target_link_libraries(BenchmarkMeasures PRIVATE
  DeformView::DeformView
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersGeneral)
