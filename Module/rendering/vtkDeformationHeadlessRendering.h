/**
 * @class vtkDeformationHeadlessRendering
 * @brief Whether VTK can render here without an X display, and the one place
 * that knows which VTK builds can.
 *
 * Debian's VTK 9.1 to 9.3 are built for GLX alone: their render windows need
 * an X server (Xvfb on a machine without a screen). VTK 9.4 and later, built
 * with EGL as Debian forky's 9.6 is, choose their window at run time and fall
 * back to EGL where no X display answers; a VTK built for EGL alone never
 * needs one. Both define VTK_OPENGL_HAS_EGL, which is what decides here.
 */
#ifndef vtkDeformationHeadlessRendering_h
#define vtkDeformationHeadlessRendering_h

#include "DeformCastModule.h" // For export macro

#include <string> // For API

class DEFORMCAST_EXPORT vtkDeformationHeadlessRendering
{
public:
  /// True where VTK's render windows open a context without an X display.
  static bool IsAvailable();

  /**
   * Ready VTK to render: true where an X display is set or VTK does without
   * one. Without a display, VTK is asked for its EGL window first
   * (VTK_DEFAULT_OPENGL_WINDOW, unless already set), so that it does not try
   * X and warn that it failed. False, with @a problem set, where rendering
   * needs the display that is missing.
   */
  static bool Prepare(std::string* problem);
};

#endif
