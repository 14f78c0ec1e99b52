#include "HeadlessContext.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <iostream>

struct HeadlessContext::Handles
{
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext Context = EGL_NO_CONTEXT;
};

HeadlessContext::HeadlessContext()
  : Context(new Handles)
{
  // Mesa's surfaceless platform needs neither a display server nor a GPU
  // (llvmpipe); eglGetPlatformDisplayEXT is an extension, looked up.
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
    eglGetProcAddress("eglGetPlatformDisplayEXT"));
  Handles& egl = *this->Context;
  if (getPlatformDisplay)
  {
    egl.Display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  EGLint major = 0, minor = 0;
  if (egl.Display == EGL_NO_DISPLAY || !eglInitialize(egl.Display, &major, &minor) ||
    !eglBindAPI(EGL_OPENGL_API))
  {
    std::cerr << "no EGL display on Mesa's surfaceless platform\n";
    return;
  }
  // The surfaceless platform has pbuffer configurations, no window ones.
  const EGLint configAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint configs = 0;
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  if (eglChooseConfig(egl.Display, configAttributes, &config, 1, &configs) && configs > 0)
  {
    egl.Context = eglCreateContext(egl.Display, config, EGL_NO_CONTEXT, contextAttributes);
  }
  // No surface: the kernels write to storage buffers only.
  this->Current = egl.Context != EGL_NO_CONTEXT &&
    eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl.Context);
  if (!this->Current)
  {
    std::cerr << "no EGL OpenGL 4.5 core context (EGL error 0x" << std::hex << eglGetError()
              << ")\n";
  }
}

HeadlessContext::~HeadlessContext()
{
  Handles& egl = *this->Context;
  if (egl.Display != EGL_NO_DISPLAY)
  {
    eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (egl.Context != EGL_NO_CONTEXT)
    {
      eglDestroyContext(egl.Display, egl.Context);
    }
    eglTerminate(egl.Display);
  }
}

const char* HeadlessContext::Backend()
{
  return "EGL (surfaceless)";
}
