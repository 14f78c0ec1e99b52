#include "vtkDeformationGPUMemory.h"

#include "DeformationOpenGL.h"

#include "vtkDataArray.h"
#include "vtkOpenGLRenderWindow.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace
{
// Mesa's software rasterisers keep textures in host memory, and what they
// report is no budget: Mesa 25.0's llvmpipe says 0.3 to 32 MiB "available"
// (of 627 GiB in all, on a 24 GiB machine), Mesa 26's 0.
bool IsSoftwareRasterizer()
{
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return renderer &&
    (std::strncmp(renderer, "llvmpipe", 8) == 0 || std::strncmp(renderer, "softpipe", 8) == 0);
}

// Planes of one block along an axis of @a size split @a blocks ways.
vtkIdType BlockPlanes(int size, int blocks)
{
  return blocks <= 1 ? size : (size - 1 + blocks - 1) / blocks + 1;
}
}

vtkIdType vtkDeformationGPUMemory::ReportedFree(vtkOpenGLRenderWindow* window)
{
  if (!window)
  {
    return Unknown;
  }
  window->MakeCurrent();
  if (IsSoftwareRasterizer())
  {
    return Unknown;
  }
  // Both report kibibytes; ATI's first value is the largest free pool.
  GLint values[4] = { 0, 0, 0, 0 };
  if (DEFORMATION_GL_HAS_EXTENSION(NVX_gpu_memory_info))
  {
    glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, values);
  }
  else if (DEFORMATION_GL_HAS_EXTENSION(ATI_meminfo))
  {
    glGetIntegerv(GL_TEXTURE_FREE_MEMORY_ATI, values);
  }
  else
  {
    return Unknown;
  }
  return glGetError() == GL_NO_ERROR && values[0] > 0 ? vtkIdType(values[0]) * 1024 : Unknown;
}

vtkIdType vtkDeformationGPUMemory::Budget(
  vtkOpenGLRenderWindow* window, vtkIdType limit, vtkIdType held)
{
  if (limit > 0)
  {
    return limit;
  }
  const vtkIdType free = ReportedFree(window);
  return free == Unknown ? Unknown : free + held;
}

vtkIdType vtkDeformationGPUMemory::TexelBytes(vtkDataArray* scalars)
{
  if (!scalars)
  {
    return 0;
  }
  const int size = scalars->GetDataType() == VTK_DOUBLE ? 4 : scalars->GetDataTypeSize();
  return vtkIdType(size) * scalars->GetNumberOfComponents();
}

vtkIdType vtkDeformationGPUMemory::BlockBytes(
  const int dimensions[3], vtkIdType texelBytes, const std::array<unsigned short, 3>& partitions)
{
  vtkIdType bytes = texelBytes;
  for (int axis = 0; axis < 3; ++axis)
  {
    bytes *= BlockPlanes(dimensions[axis], partitions[axis]);
  }
  return bytes;
}

bool vtkDeformationGPUMemory::SplitWithin(const int dimensions[3], vtkIdType texelBytes,
  vtkIdType budget, std::array<unsigned short, 3>& partitions)
{
  std::array<int, 3> axes = { 0, 1, 2 };
  std::stable_sort(axes.begin(), axes.end(),
    [dimensions](int a, int b) { return dimensions[a] > dimensions[b]; });
  for (int axis : axes)
  {
    while (BlockBytes(dimensions, texelBytes, partitions) > budget &&
      BlockPlanes(dimensions[axis], partitions[axis]) > 2 && partitions[axis] < 65535)
    {
      ++partitions[axis];
    }
  }
  return BlockBytes(dimensions, texelBytes, partitions) <= budget;
}

std::string vtkDeformationGPUMemory::Describe(vtkIdType bytes)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.1f MiB (%lld bytes)", double(bytes) / (1024.0 * 1024.0),
    static_cast<long long>(bytes));
  return text;
}
