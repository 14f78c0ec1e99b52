# One ITK DisplacementFieldJacobianDeterminantFilter update, timed, for
# BenchmarkMeasuresOneShot's comparison: outside the main build, because ITK
# (Debian's libinsighttoolkit5-dev) is large and no part of DeformCast needs it.
#   cmake -S Testing/Benchmarks/ItkJacobian -B build-itk -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-itk
cmake_minimum_required(VERSION 3.16)
project(ItkJacobianBenchmark C CXX) # C: ITK's HDF5 lookup compiles a C test
set(CMAKE_CXX_STANDARD 17)
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIOMeta ITKDisplacementField)
include(${ITK_USE_FILE})
add_executable(ItkJacobianUpdate ItkJacobianUpdate.cxx)
target_link_libraries(ItkJacobianUpdate PRIVATE ${ITK_LIBRARIES})
