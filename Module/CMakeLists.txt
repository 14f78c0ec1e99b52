# One module, its sources grouped by concern: core/ (the grid and the CPU
# twins of the shader math, shared by all), measures/ (the CPU reference
# filters), io/ (files), sources/ (synthetic scenes), rendering/ (the mapper
# and the parts it splices into VTK's ray caster), slices/ (planes through
# field and anatomy, from VTK's own filters), transforms/ (the transforms
# registration tools write: their files, and their exact evaluation).
set(classes
  core/vtkDeformationVersion
  measures/vtkDeformationContourness
  measures/vtkDeformationMeasures
  measures/vtkDeformationStatistics
  io/vtkDeformationFieldReader
  rendering/vtkDeformationVolumeMapper
  rendering/vtkDeformationVolumeProperty
  sources/vtkSyntheticDeformationSource
  sources/vtkSyntheticKneeSource
  transforms/vtkDeformationBSplineChain
  transforms/vtkDeformationBSplineTransform
  transforms/vtkDeformationDisplacementTransform
  transforms/vtkDeformationFieldTransform
  transforms/vtkDeformationSumTransform
  transforms/vtkDeformationTransformFieldReader
  transforms/vtkDeformationTransformReader
  transforms/vtkDeformationTransformSampler)
# The slice view needs two modules that the VTKs ParaView bundles (5.11's
# 9.2, 5.13's 9.3) leave out; the plugin has ParaView's own slices.
set(deformcast_slices OFF)
if (TARGET VTK::ImagingStatistics AND TARGET VTK::RenderingImage)
  set(deformcast_slices ON)
  list(APPEND classes slices/vtkDeformationSliceView)
endif ()

# The mapper's parts: not installed, not for embedding.
set(private_classes
  rendering/vtkDeformationBSplineBounds
  rendering/vtkDeformationBSplineTexture
  rendering/vtkDeformationContextMode
  rendering/vtkDeformationDigitalFolds
  rendering/vtkDeformationFieldTexture
  rendering/vtkDeformationFocusMode
  rendering/vtkDeformationGPUMemory
  rendering/vtkDeformationGrowthMeasure
  rendering/vtkDeformationLighting
  rendering/vtkDeformationProxyVolume
  rendering/vtkDeformationRayCoverage
  rendering/vtkDeformationScalarGradient
  rendering/vtkDeformationScalarVisibility
  rendering/vtkDeformationShaderPass
  rendering/vtkDeformationSkipGrid
  rendering/vtkDeformationSmearMode
  rendering/vtkDeformationStripes
  rendering/vtkDeformationTexture
  rendering/vtkDeformationTransferTable)

# Not vtkObjects: nothing for VTK's wrappers to parse (GLM templates would
# cost them minutes).
set(nowrap_classes
  core/vtkDeformationMessageCapture
  io/vtkDeformationIO
  rendering/vtkDeformationHeadlessRendering
  rendering/vtkDeformationRaycasterInterface
  rendering/vtkDeformationShaderLibrary
  rendering/vtkDeformationShaderVariant)
set(nowrap_headers
  core/DeformationBSpline.h
  core/DeformationHalfFloat.h
  core/DeformationMath.h)
# Shared by the implementations, not installed.
set(private_headers
  core/DeformationGrid.h
  core/DeformationIsolation.h
  core/DeformationLargeAllocation.h
  io/DeformationMetaImage.h
  io/DeformationNIfTI.h
  io/DeformationVectorConventions.h
  measures/DeformationCentralDifferences.h
  measures/DeformationDigitalJacobians.h
  measures/DeformationFieldValues.h
  measures/DeformationGaussianDerivatives.h
  measures/DeformationGaussianKernels.h
  measures/DeformationMeasureOutputs.h
  measures/DeformationMeasureWriter.h
  measures/DeformationProgress.h
  measures/DeformationTransformDerivatives.h
  measures/DeformationUnitScaleDifferences.h
  measures/DeformationVectorisation.h
  rendering/DeformationOpenGL.h
  transforms/DeformationLinearTransforms.h
  transforms/DeformationTransformEvaluation.h
  transforms/DeformationTransformFiles.h
  transforms/DeformationTransformSampling.h
  transforms/DeformationTransformText.h)
set(private_sources
  core/DeformationGrid.cxx
  core/DeformationIsolation.cxx
  core/DeformationLargeAllocation.cxx
  io/DeformationMetaImage.cxx
  io/DeformationNIfTI.cxx
  io/DeformationVectorConventions.cxx
  measures/DeformationCentralDifferences.cxx
  measures/DeformationDigitalJacobians.cxx
  measures/DeformationGaussianDerivatives.cxx
  measures/DeformationGaussianKernels.cxx
  measures/DeformationMeasureOutputs.cxx
  measures/DeformationMeasureWriter.cxx
  measures/DeformationProgress.cxx
  measures/DeformationTransformDerivatives.cxx
  measures/DeformationUnitScaleDifferences.cxx
  transforms/DeformationElastixParameterFile.cxx
  transforms/DeformationElastixTransforms.cxx
  transforms/DeformationItkHdf5File.cxx
  transforms/DeformationItkTextFile.cxx
  transforms/DeformationItkTransforms.cxx
  transforms/DeformationLinearTransforms.cxx
  transforms/DeformationMatlabFile.cxx
  transforms/DeformationTransformPieces.cxx
  transforms/DeformationTransformSampling.cxx)
set(source_folders core io measures rendering slices sources transforms)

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
configure_file(rendering/DeformationShaderTable.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/DeformationShaderTable.h" @ONLY)
# The project's version (VERSION, through project()), for vtkDeformationVersion.
configure_file(core/DeformationVersionMacros.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/DeformationVersionMacros.h" @ONLY)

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
    measures/DeformationCentralDifferences.cxx
    measures/DeformationGaussianDerivatives.cxx
    measures/DeformationMeasureWriter.cxx
    measures/DeformationUnitScaleDifferences.cxx
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
endif ()

# A fuzzing build reads in this process what is read in a child elsewhere
# (DeformationIsolation.h): a child's coverage would not reach the fuzzer.
if (DEFORMCAST_FUZZ)
  set_source_files_properties(core/DeformationIsolation.cxx
    PROPERTIES COMPILE_DEFINITIONS DEFORMCAST_FUZZ_IN_PROCESS)
endif ()

# Headers include each other by name, whatever their folder (installed
# headers land in one directory).
foreach (folder IN LISTS source_folders)
  vtk_module_include(DeformCast::DeformCast
    PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${folder}>")
endforeach ()

vtk_module_find_package(PACKAGE glm)
vtk_module_link(DeformCast::DeformCast PUBLIC glm::glm)
# Optional dependencies are linked only where the VTK release's module
# system counts them as found; the slice view needs them wherever it is built.
if (deformcast_slices)
  vtk_module_link(DeformCast::DeformCast PRIVATE VTK::ImagingStatistics VTK::RenderingImage)
endif ()
