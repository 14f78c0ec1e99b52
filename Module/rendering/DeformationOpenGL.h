// OpenGL as VTK loads it: the one place that knows VTK's loader. VTK 9.4
// replaced GLEW with glad (and the module VTK::opengl with VTK::glad, which
// VTK::RenderingOpenGL2 brings either way), so the header and the names of
// the extension flags differ; everything else of OpenGL is the same.
#ifndef DeformationOpenGL_h
#define DeformationOpenGL_h

#if __has_include("vtk_glad.h")
#include "vtk_glad.h"
// Whether the current context has @a extension (GL_ prefix left out), from
// the flag the loader set once per context: no extension scan.
#define DEFORMATION_GL_HAS_EXTENSION(extension) (GLAD_GL_##extension != 0)
#else
#include "vtk_glew.h"
#define DEFORMATION_GL_HAS_EXTENSION(extension) (GLEW_##extension != 0)
#endif

#endif
