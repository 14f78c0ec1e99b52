#include "DeformationTransformDerivatives.h"

#include "DeformationMeasureWriter.h"
#include "DeformationTransformEvaluation.h"
#include "DeformationTransformSampling.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"

namespace
{
template <typename Value>
void ComputeInto(vtkAbstractTransform* transform, vtkImageData* grid, Value* displacement,
  const deformcast::MeasureWriter& writer, vtkAlgorithm* algorithm)
{
  const glm::dmat3 indexToPhysical = deformcast::IndexToPhysical(grid);
  const deformcast::TransformEvaluator evaluate(transform);
  deformcast::ForEachGridRow(grid, algorithm,
    [&](vtkIdType first, const std::vector<glm::dvec3>& points)
    {
      deformcast::RowGradients row;
      row.Resize(static_cast<int>(points.size()));
      for (size_t i = 0; i < points.size(); ++i)
      {
        glm::dmat3 gradient;
        const glm::dvec3 u = evaluate(points[i], &gradient);
        // The writer takes derivatives along the index axes: du/dx dx/di.
        const glm::dmat3 indexGradient = gradient * indexToPhysical;
        for (int component = 0; component < 3; ++component)
        {
          row.Displacement[component][i] = u[component];
          if (displacement)
          {
            displacement[3 * (first + i) + component] = static_cast<Value>(u[component]);
          }
          for (int axis = 0; axis < 3; ++axis)
          {
            row.IndexGradient[axis][component][i] = indexGradient[axis][component];
          }
        }
      }
      writer.WriteRow(first, row);
    });
}
}

namespace deformcast
{
void ComputeTransformDerivatives(vtkAbstractTransform* transform, vtkImageData* grid,
  vtkDataArray* displacement, const MeasureWriter& writer, vtkAlgorithm* algorithm)
{
  if (auto* doubles = vtkDoubleArray::FastDownCast(displacement))
  {
    ComputeInto(transform, grid, doubles->GetPointer(0), writer, algorithm);
  }
  else
  {
    auto* floats = vtkFloatArray::FastDownCast(displacement);
    ComputeInto(transform, grid, floats ? floats->GetPointer(0) : nullptr, writer, algorithm);
  }
}
}
