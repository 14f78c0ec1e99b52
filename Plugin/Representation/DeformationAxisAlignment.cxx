#include "DeformationAxisAlignment.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

namespace
{
/// Copies @a from's tuples to @a to over a grid of @a dimensions, reversed along the flipped axes.
void CopyFlipped(vtkDataSetAttributes* from, vtkDataSetAttributes* to, const int dimensions[3],
  const bool flipped[3])
{
  const vtkIdType count = vtkIdType(dimensions[0]) * dimensions[1] * dimensions[2];
  to->CopyAllocate(from, count);
  vtkIdType target = 0;
  for (int k = 0; k < dimensions[2]; ++k)
    for (int j = 0; j < dimensions[1]; ++j)
      for (int i = 0; i < dimensions[0]; ++i, ++target)
      {
        const int source[3] = { flipped[0] ? dimensions[0] - 1 - i : i,
          flipped[1] ? dimensions[1] - 1 - j : j, flipped[2] ? dimensions[2] - 1 - k : k };
        to->CopyData(from,
          source[0] + vtkIdType(dimensions[0]) * (source[1] + vtkIdType(dimensions[1]) * source[2]),
          target);
      }
}
}

bool deformcast::AlignFlippedAxes(vtkImageData* image)
{
  const double* direction = image->GetDirectionMatrix()->GetData();
  bool flipped[3], any = false;
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      const double entry = direction[3 * row + column];
      if (row == column ? std::abs(entry) != 1.0 : entry != 0.0)
      {
        return false;
      }
    }
    flipped[row] = direction[4 * row] < 0.0;
    any = any || flipped[row];
  }
  if (!any)
  {
    return true;
  }
  int extent[6], points[3], cells[3];
  image->GetExtent(extent);
  for (int axis = 0; axis < 3; ++axis)
  {
    points[axis] = extent[2 * axis + 1] - extent[2 * axis] + 1;
    cells[axis] = std::max(points[axis] - 1, 1);
    if (flipped[axis])
    {
      const int low = extent[2 * axis];
      extent[2 * axis] = -extent[2 * axis + 1];
      extent[2 * axis + 1] = -low;
    }
  }
  vtkNew<vtkImageData> aligned;
  aligned->SetExtent(extent);
  aligned->SetOrigin(image->GetOrigin());
  aligned->SetSpacing(image->GetSpacing());
  CopyFlipped(image->GetPointData(), aligned->GetPointData(), points, flipped);
  CopyFlipped(image->GetCellData(), aligned->GetCellData(), cells, flipped);
  aligned->GetFieldData()->ShallowCopy(image->GetFieldData());
  image->ShallowCopy(aligned);
  return true;
}
