// An OpenGL 4.5 core context with no window and no X server, current on the
// calling thread for the object's life: OSMesa where Mesa still has it (up
// to 24.x), EGL's surfaceless platform otherwise (Mesa 25 removed OSMesa).
// HeadlessContextOSMesa.cxx and HeadlessContextEGL.cxx implement it, each in
// a library of its own (Testing/GLSL/CMakeLists.txt); both give llvmpipe on a
// machine without a GPU. The GL entry points come from the library that an
// implementation links (OSMesa, or GLVND's libOpenGL).
#ifndef HeadlessContext_h
#define HeadlessContext_h

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <memory>

class HeadlessContext
{
public:
  HeadlessContext();
  ~HeadlessContext();
  /// False, with the reason on stderr, when no such context could be made.
  bool IsCurrent() const { return this->Current; }
  /// "OSMesa" or "EGL (surfaceless)".
  static const char* Backend();

private:
  struct Handles;
  std::unique_ptr<Handles> Context;
  bool Current = false;

  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
};

#endif
