set(classes
  vtkDeformationContourness
  vtkDeformationMeasures
  vtkDeformationVolumeMapper
  vtkDeformationVolumeProperty
  vtkSyntheticDeformationSource
  vtkSyntheticKneeSource)

# The mapper's parts: not installed, not for embedding.
set(private_classes
  vtkDeformationContextMode
  vtkDeformationFieldTexture
  vtkDeformationFocusMode
  vtkDeformationGrowthMeasure
  vtkDeformationProxyVolume
  vtkDeformationRayCoverage
  vtkDeformationShaderPass
  vtkDeformationTexture
  vtkDeformationTransferTable)

# Not vtkObjects: nothing for VTK's wrappers to parse (GLM templates would
# cost them minutes).
set(nowrap_classes
  vtkDeformationIO
  vtkDeformationMessageCapture
  vtkDeformationShaderLibrary
  vtkDeformationShaderVariant)
set(nowrap_headers
  DeformationMath.h)
# Shared by the filters' implementations, not installed.
set(private_headers
  DeformationCentralDifferences.h
  DeformationFieldValues.h
  DeformationGaussianDerivatives.h
  DeformationGaussianKernels.h
  DeformationGrid.h
  DeformationLargeAllocation.h
  DeformationMeasureOutputs.h
  DeformationMeasureWriter.h
  DeformationMetaImage.h
  DeformationNIfTI.h
  DeformationProgress.h
  DeformationUnitScaleDifferences.h
  DeformationVectorisation.h)
set(private_sources
  DeformationCentralDifferences.cxx
  DeformationGaussianDerivatives.cxx
  DeformationGaussianKernels.cxx
  DeformationGrid.cxx
  DeformationLargeAllocation.cxx
  DeformationMeasureOutputs.cxx
  DeformationMeasureWriter.cxx
  DeformationMetaImage.cxx
  DeformationNIfTI.cxx
  DeformationProgress.cxx
  DeformationUnitScaleDifferences.cxx)

# Every file in Shaders/ is compiled into the library as a C string, and a
# table maps file names to those strings: nothing is read from disk at run
# time.
file(GLOB shader_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/../Shaders/*.glsl")
list(SORT shader_files)
set(shader_sources)
set(shader_table_includes "")
set(shader_table_entries "")
foreach (shader_file IN LISTS shader_files)
  get_filename_component(shader_file_name "${shader_file}" NAME)
  get_filename_component(shader_stem "${shader_file}" NAME_WE)
  set(shader_symbol "deformcast_shader_${shader_stem}")
  vtk_encode_string(
    INPUT         "${shader_file}"
    NAME          "${shader_symbol}"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND shader_sources "${shader_source}")
  string(APPEND shader_table_includes "#include \"${shader_symbol}.h\"\n")
  string(APPEND shader_table_entries "  { \"${shader_file_name}\", ${shader_symbol} },\n")
endforeach ()
configure_file(DeformationShaderTable.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/DeformationShaderTable.h" @ONLY)

vtk_module_add_module(DeformCast::DeformCast
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers}
  SOURCES ${private_sources} ${shader_sources})

# The first two change no result in the default floating-point environment;
# together they let GCC vectorise the per-voxel loops (sqrt without an errno
# branch, both sides of a select computed). The third keeps every CPU's
# clone of those loops to the same roundings: no fused multiply-add where
# AVX-512 has one. Every source that instantiates such a loop
# (DeformationVectorisation.h) takes them.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(
    DeformationCentralDifferences.cxx
    DeformationGaussianDerivatives.cxx
    DeformationMeasureWriter.cxx
    DeformationUnitScaleDifferences.cxx
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
endif ()

vtk_module_find_package(PACKAGE glm)
vtk_module_link(DeformCast::DeformCast PUBLIC glm::glm)
