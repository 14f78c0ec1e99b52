/**
 * @class vtkDeformationGPUMemory
 * @brief The GPU memory the mapper's textures may take, and how the scalar
 * volume is split into blocks to stay within it.
 *
 * The field's textures (the field, the measure texture) are read anywhere a
 * ray goes and cannot be split: a field that does not fit is refused with
 * an error saying how much it needs. The scalar volume goes through VTK's
 * own partitioning, which streams one block at a time: it is split into as
 * many blocks as it takes for one block to fit what the field leaves.
 *
 * The budget is vtkDeformationVolumeMapper's GPUMemoryLimit when set, else
 * what the GPU reports free (NVIDIA's GL_NVX_gpu_memory_info, AMD's
 * GL_ATI_meminfo) plus what the mapper holds already. Mesa's software
 * rasterisers (llvmpipe, softpipe) keep textures in host memory and their
 * reports are ignored; Intel reports nothing: there only the driver's
 * GL_OUT_OF_MEMORY (vtkDeformationTexture) stands between a too-large field
 * and the draw.
 */
#ifndef vtkDeformationGPUMemory_h
#define vtkDeformationGPUMemory_h

#include "vtkType.h" // For vtkIdType

#include <array>  // For partitions
#include <string> // For descriptions

class vtkDataArray;
class vtkOpenGLRenderWindow;

class vtkDeformationGPUMemory
{
public:
  /// Budget of a mapper without a limit whose GPU does not report memory.
  static constexpr vtkIdType Unknown = -1;

  /// Bytes the GPU reports free for textures now, or Unknown.
  static vtkIdType ReportedFree(vtkOpenGLRenderWindow* window);

  /// The limit when one is set (> 0), else ReportedFree plus @a held.
  static vtkIdType Budget(vtkOpenGLRenderWindow* window, vtkIdType limit, vtkIdType held);

  /// Bytes per texel of @a scalars as VTK 9.1 uploads them (doubles as floats).
  static vtkIdType TexelBytes(vtkDataArray* scalars);

  /**
   * Blocks along each axis, starting from @a partitions (the texture-size
   * split), so that one block of a volume of @a dimensions at @a texelBytes
   * per texel fits @a budget bytes. The longest axis is split first;
   * neighbouring blocks share a plane. False when no split fits (a block
   * needs two planes along each split axis).
   */
  static bool SplitWithin(const int dimensions[3], vtkIdType texelBytes, vtkIdType budget,
    std::array<unsigned short, 3>& partitions);

  /// Bytes of one block of a volume split into @a partitions.
  static vtkIdType BlockBytes(
    const int dimensions[3], vtkIdType texelBytes, const std::array<unsigned short, 3>& partitions);

  /// "85.3 MiB (89443584 bytes)".
  static std::string Describe(vtkIdType bytes);
};

#endif
