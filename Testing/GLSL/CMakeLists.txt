# The GLSL harness: DeformCast's Shaders/ functions run in a headless OpenGL
# context, outside VTK, for comparison with the CPU reference. It links only
# the headless GL library (which exports the GL entry points), never VTK's
# OpenGL. The context (HeadlessContext.h) is OSMesa where Mesa has it
# (Debian 12 and 13) and EGL's surfaceless platform where it does not (Mesa
# 25.1 and later: Debian forky). Where both exist, a second harness on EGL
# runs the contourness test too, so that both stay tested.
find_library(OSMESA_LIBRARY OSMesa)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_package(OpenGL COMPONENTS OpenGL EGL)
set(headless_backends)
if (OSMESA_LIBRARY AND OSMESA_INCLUDE_DIR)
  add_library(deformcast-headless-osmesa STATIC HeadlessContextOSMesa.cxx)
  target_include_directories(deformcast-headless-osmesa PRIVATE "${OSMESA_INCLUDE_DIR}")
  target_link_libraries(deformcast-headless-osmesa PUBLIC "${OSMESA_LIBRARY}")
  list(APPEND headless_backends osmesa)
endif ()
if (TARGET OpenGL::EGL AND TARGET OpenGL::OpenGL)
  add_library(deformcast-headless-egl STATIC HeadlessContextEGL.cxx)
  target_link_libraries(deformcast-headless-egl PUBLIC OpenGL::EGL OpenGL::OpenGL)
  list(APPEND headless_backends egl)
endif ()
if (NOT headless_backends)
  message(FATAL_ERROR "No headless OpenGL for the GLSL harness: install libosmesa6-dev (Mesa "
    "up to 25.0) or libegl-dev and libopengl-dev (scripts/setup.sh does).")
endif ()
foreach (backend IN LISTS headless_backends)
  target_include_directories(deformcast-headless-${backend} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
endforeach ()
list(GET headless_backends 0 headless_backend)
set(deformcast_headless_context deformcast-headless-${headless_backend} PARENT_SCOPE)

add_executable(deformcast-glsl-harness GlslHarness.cxx)
target_link_libraries(deformcast-glsl-harness PRIVATE deformcast-headless-${headless_backend})
set(deformcast_glsl_harness "$<TARGET_FILE:deformcast-glsl-harness>" PARENT_SCOPE)
list(LENGTH headless_backends backend_count)
if (backend_count GREATER 1)
  add_executable(deformcast-glsl-harness-egl GlslHarness.cxx)
  target_link_libraries(deformcast-glsl-harness-egl PRIVATE deformcast-headless-egl)
  set(deformcast_glsl_harness_egl "$<TARGET_FILE:deformcast-glsl-harness-egl>" PARENT_SCOPE)
endif ()
message(STATUS "DeformCast's GLSL harness: ${headless_backends} (the first runs every harness test)")
set(deformcast_growth_kernel "${CMAKE_CURRENT_SOURCE_DIR}/GrowthKernel.comp" PARENT_SCOPE)
set(deformcast_surface_kernel "${CMAKE_CURRENT_SOURCE_DIR}/SurfaceKernel.comp" PARENT_SCOPE)
set(deformcast_bspline_kernel "${CMAKE_CURRENT_SOURCE_DIR}/BSplineKernel.comp" PARENT_SCOPE)
set(deformcast_contourness_interface "${CMAKE_CURRENT_SOURCE_DIR}/RaycasterStandIn.glsl"
  PARENT_SCOPE)
set(deformcast_contourness_kernel "${CMAKE_CURRENT_SOURCE_DIR}/ContournessKernel.comp" PARENT_SCOPE)

deformcast_finish_test_folder()
