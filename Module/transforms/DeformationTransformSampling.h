/**
 * @file DeformationTransformSampling.h
 * @brief A transform evaluated at every point of a grid, row by row on
 * vtkSMPTools' threads: the sampler's displacement and the measures'
 * analytic derivatives both go through it (private to the module).
 */
#ifndef DeformationTransformSampling_h
#define DeformationTransformSampling_h

#include "DeformationGrid.h"
#include "DeformationProgress.h"

#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

#include <vector>

class vtkAbstractTransform;
class vtkAlgorithm;
class vtkDataArray;

namespace deformcast
{
/**
 * Calls @a visit(firstPoint, points) for every row of @a grid, threaded,
 * with the row's physical points (the grid's index-to-physical map, exactly
 * as vtkImageData applies it), reporting progress to @a algorithm.
 */
template <typename Visit>
void ForEachGridRow(vtkImageData* grid, vtkAlgorithm* algorithm, const Visit& visit)
{
  const Grid sizes = MakeGrid(grid);
  const AffineMap toPhysical = AffineMapFromRowMajor(grid->GetIndexToPhysicalMatrix()->GetData());
  const int* extent = grid->GetExtent();
  const vtkIdType rows = static_cast<vtkIdType>(sizes.Size[1]) * sizes.Size[2];
  ProgressReporter progress(algorithm, rows);
  vtkSMPTools::For(0, rows,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<glm::dvec3> points(sizes.Size[0]);
      for (vtkIdType row = begin; row < end; ++row)
      {
        const int j = static_cast<int>(row % sizes.Size[1]);
        const int k = static_cast<int>(row / sizes.Size[1]);
        for (int i = 0; i < sizes.Size[0]; ++i)
        {
          points[i] = toPhysical(glm::dvec3(extent[0] + i, extent[2] + j, extent[4] + k));
        }
        visit(sizes.Tuple(0, j, k), points);
      }
      progress.Advance(end - begin);
    });
}

/**
 * u = T(x) - x at every point of @a grid, a 3-component array named
 * Displacement (double or float); null where the memory cannot be had.
 */
vtkSmartPointer<vtkDataArray> SampleDisplacement(
  vtkAbstractTransform* transform, vtkImageData* grid, bool asDouble, vtkAlgorithm* algorithm);
}

#endif
