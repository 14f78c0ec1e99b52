# The GLSL harness: DeformCast's Shaders/ functions run in a headless OSMesa
# context, outside VTK, for comparison with the CPU reference. It links only
# OSMesa (which exports the GL entry points), never VTK's GLX-based OpenGL.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_executable(deformcast-glsl-harness GlslHarness.cxx)
target_include_directories(deformcast-glsl-harness PRIVATE "${OSMESA_INCLUDE_DIR}")
target_link_libraries(deformcast-glsl-harness PRIVATE "${OSMESA_LIBRARY}")
set(deformcast_glsl_harness "$<TARGET_FILE:deformcast-glsl-harness>" PARENT_SCOPE)
set(deformcast_growth_kernel "${CMAKE_CURRENT_SOURCE_DIR}/GrowthKernel.comp" PARENT_SCOPE)
set(deformcast_surface_kernel "${CMAKE_CURRENT_SOURCE_DIR}/SurfaceKernel.comp" PARENT_SCOPE)
set(deformcast_contourness_interface "${CMAKE_CURRENT_SOURCE_DIR}/RaycasterStandIn.glsl"
  PARENT_SCOPE)
set(deformcast_contourness_kernel "${CMAKE_CURRENT_SOURCE_DIR}/ContournessKernel.comp" PARENT_SCOPE)

deformcast_label_sanitized_tests()
