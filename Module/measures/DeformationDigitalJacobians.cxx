#include "DeformationDigitalJacobians.h"

#include "vtkImageData.h"
#include "vtkSMPTools.h"

#include <cmath>

namespace deformcast
{
const char* const DigitalStencilNames[DigitalStencilCount] = { "+++", "++-", "+-+", "+--", "-++",
  "-+-", "--+", "---", "J1*", "J2*" };

namespace
{
template <typename T>
DigitalStencils<T> StencilsOf(const T* values, vtkImageData* field)
{
  return DigitalStencils<T>(values, MakeGrid(field), glm::inverse(IndexToPhysical(field)));
}
}

DigitalVoxel ClassifyDigital(const DigitalDeterminants& determinants)
{
  DigitalVoxel voxel{ false, 0.0 };
  for (double determinant : determinants)
  {
    if (std::isfinite(determinant))
    {
      voxel.Folded = voxel.Folded || determinant <= 0.0;
      voxel.NonDiffeomorphicVolume -= std::min(determinant, 0.0) / 12.0;
    }
    else
    {
      voxel.Folded = true;
    }
  }
  return voxel;
}

DigitalDeterminants ComputeDigitalDeterminants(
  vtkImageData* field, vtkDataArray* displacement, int i, int j, int k)
{
  DigitalDeterminants determinants{};
  RunOnRawValues(displacement,
    [&](const auto* values) { determinants = StencilsOf(values, field).At(i, j, k); });
  return determinants;
}

template <typename Real>
void ComputeDigitalFolds(
  vtkImageData* field, vtkDataArray* displacement, unsigned char* folded, Real* volume)
{
  RunOnRawValues(displacement,
    [&](const auto* values)
    {
      const auto stencils = StencilsOf(values, field);
      const Grid grid = MakeGrid(field);
      vtkSMPTools::For(0, static_cast<vtkIdType>(grid.Size[1]) * grid.Size[2],
        [&](vtkIdType firstRow, vtkIdType endRow)
        {
          for (vtkIdType row = firstRow; row < endRow; ++row)
          {
            const int j = static_cast<int>(row % grid.Size[1]);
            const int k = static_cast<int>(row / grid.Size[1]);
            for (int i = 0; i < grid.Size[0]; ++i)
            {
              const DigitalVoxel voxel = ClassifyDigital(stencils.At(i, j, k));
              const vtkIdType tuple = grid.Tuple(i, j, k);
              if (folded)
              {
                folded[tuple] = voxel.Folded ? 1 : 0;
              }
              if (volume)
              {
                volume[tuple] = static_cast<Real>(voxel.NonDiffeomorphicVolume);
              }
            }
          }
        });
    });
}

template void ComputeDigitalFolds<float>(vtkImageData*, vtkDataArray*, unsigned char*, float*);
template void ComputeDigitalFolds<double>(vtkImageData*, vtkDataArray*, unsigned char*, double*);
}
