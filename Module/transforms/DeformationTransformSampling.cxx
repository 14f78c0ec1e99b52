#include "DeformationTransformSampling.h"

#include "DeformationTransformEvaluation.h"

#include "vtkAlgorithm.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"

namespace
{
template <typename Array>
vtkSmartPointer<vtkDataArray> Sample(
  vtkAbstractTransform* transform, vtkImageData* grid, vtkAlgorithm* algorithm)
{
  auto displacement = vtkSmartPointer<Array>::New();
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  if (!displacement->Allocate(3 * grid->GetNumberOfPoints()))
  {
    return nullptr;
  }
  displacement->SetNumberOfTuples(grid->GetNumberOfPoints());
  auto* values = displacement->GetPointer(0);
  const deformcast::TransformEvaluator evaluate(transform);
  deformcast::ForEachGridRow(grid, algorithm,
    [&](vtkIdType first, const std::vector<glm::dvec3>& points)
    {
      for (size_t i = 0; i < points.size(); ++i)
      {
        const glm::dvec3 u = evaluate(points[i], nullptr);
        for (int component = 0; component < 3; ++component)
        {
          values[3 * (first + i) + component] =
            static_cast<typename Array::ValueType>(u[component]);
        }
      }
    });
  return displacement;
}
}

namespace deformcast
{
vtkSmartPointer<vtkDataArray> SampleDisplacement(
  vtkAbstractTransform* transform, vtkImageData* grid, bool asDouble, vtkAlgorithm* algorithm)
{
  return asDouble ? Sample<vtkDoubleArray>(transform, grid, algorithm)
                  : Sample<vtkFloatArray>(transform, grid, algorithm);
}
}
