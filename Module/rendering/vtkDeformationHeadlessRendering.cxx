#include "vtkDeformationHeadlessRendering.h"

#include "vtkRenderingOpenGLConfigure.h"

#include <cstdlib>

bool vtkDeformationHeadlessRendering::IsAvailable()
{
#ifdef VTK_OPENGL_HAS_EGL
  return true;
#else
  return false;
#endif
}

bool vtkDeformationHeadlessRendering::Prepare(std::string* problem)
{
  const char* display = std::getenv("DISPLAY");
  if (display && *display)
  {
    return true;
  }
  if (!IsAvailable())
  {
    if (problem)
    {
      *problem = "no X display for OpenGL (this VTK renders through X only: run it under "
                 "xvfb-run -a)";
    }
    return false;
  }
  setenv("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow", 0);
  return true;
}
