# The GLSL harness: DeformView's Shaders/ functions run in a headless OSMesa
# context, outside VTK, for comparison with the CPU reference. It links only
# OSMesa (which exports the GL entry points), never VTK's GLX-based OpenGL.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_executable(deformview-glsl-harness GlslHarness.cxx)
target_include_directories(deformview-glsl-harness PRIVATE "${OSMESA_INCLUDE_DIR}")
target_link_libraries(deformview-glsl-harness PRIVATE "${OSMESA_LIBRARY}")
set(deformview_glsl_harness "$<TARGET_FILE:deformview-glsl-harness>" PARENT_SCOPE)
set(deformview_growth_kernel "${CMAKE_CURRENT_SOURCE_DIR}/GrowthKernel.comp" PARENT_SCOPE)
