#include "HeadlessContext.h"

#include <GL/osmesa.h>

#include <iostream>
#include <vector>

struct HeadlessContext::Handles
{
  OSMesaContext Context = nullptr;
  std::vector<unsigned char> Pixels = std::vector<unsigned char>(4 * 4 * 4, 0);
};

HeadlessContext::HeadlessContext()
  : Context(new Handles)
{
  const int attributes[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
    OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0 };
  this->Context->Context = OSMesaCreateContextAttribs(attributes, nullptr);
  this->Current = this->Context->Context &&
    OSMesaMakeCurrent(this->Context->Context, this->Context->Pixels.data(), GL_UNSIGNED_BYTE, 4, 4);
  if (!this->Current)
  {
    std::cerr << "no OSMesa OpenGL 4.5 core context\n";
  }
}

HeadlessContext::~HeadlessContext()
{
  if (this->Context->Context)
  {
    OSMesaDestroyContext(this->Context->Context);
  }
}

const char* HeadlessContext::Backend()
{
  return "OSMesa";
}
