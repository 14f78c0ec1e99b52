// WarpBrain: the two scans of the brain example (paper fig. 7). It reads a
// brain (Colin27's ch2.nii.gz), averages it down to a coarser grid when
// asked, and writes it as the fixed image beside a moving copy warped by a
// known field: ventricle- and lesion-like growth, atrophy-like shrinkage and
// a small translation. The truth the registration should find is written
// beside them.
//
//   WarpBrain BRAIN.nii.gz SPACING_MM OUT_DIR [EXTRACTED.nii.gz]
//
// writes OUT_DIR/fixed.mha, OUT_DIR/moving.mha, OUT_DIR/truth.vti (the warp's
// field v and its analytic growth) and OUT_DIR/blobs.txt (one line per blob:
// name, LPS centre in mm, the growth sign and value the registration's
// field should show there); with the skull-stripped brain on the same grid
// (Colin27's ch2bet.nii.gz), also OUT_DIR/brain-mask.mha, 1 in the brain
// and 0 elsewhere on the fixed scan's grid, for deformcast render --mask.
//
// The moving scan is moving(x) = fixed(x + v(x)). A registration of fixed
// to moving finds T with moving(T(x)) = fixed(x), so T = (id + v)^-1: where v
// is a sink (contracting), T expands, and the follow-up scan shows growth.
// At a blob's centre v is the translation alone, so det J_T there is
// 1 / det J_v, and T's growth is minus v's (paper eq. 1's symmetry).
#include "vtkDeformationIO.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
struct Blob
{
  const char* Name;
  double CentreRAS[3]; // MNI mm, as atlases give them
  int Type;            // SINK grows the follow-up, SOURCE shrinks it
  double Strength;
};

// On the edges of structures, where a registration sees the change: the left
// lateral ventricle's body enlarging, a growing lesion at the right caudate's
// edge, atrophy of the right hippocampus and of left frontal cortex.
// Falloff radius 9 mm; the sinks reach det J_v = 0.75^3, the sources 1.2^3.
const Blob Blobs[] = {
  { "ventricle", { -14.0, -2.0, 20.0 }, vtkSyntheticDeformationSource::SINK, 0.25 },
  { "lesion", { 16.0, 12.0, 10.0 }, vtkSyntheticDeformationSource::SINK, 0.25 },
  { "hippocampus", { 28.0, -22.0, -12.0 }, vtkSyntheticDeformationSource::SOURCE, 0.2 },
  { "frontal", { -32.0, 38.0, 22.0 }, vtkSyntheticDeformationSource::SOURCE, 0.2 },
};
constexpr double FalloffRadius = 9.0;
// A small shift of the whole head, in mm (LPS): what repositioning leaves.
const double Translation[3] = { 1.2, -0.8, 0.6 };

/// The brain averaged over blocks of @a factor^3 voxels, its geometry kept.
vtkSmartPointer<vtkImageData> Downsample(vtkImageData* brain, int factor)
{
  int in[3];
  brain->GetDimensions(in);
  const int out[3] = { in[0] / factor, in[1] / factor, in[2] / factor };
  auto coarse = vtkSmartPointer<vtkImageData>::New();
  coarse->SetDimensions(out);
  double spacing[3];
  brain->GetSpacing(spacing);
  coarse->SetSpacing(spacing[0] * factor, spacing[1] * factor, spacing[2] * factor);
  // The block's centre: half a coarse voxel less half a fine one, along
  // the direction's columns.
  const double shift = 0.5 * (factor - 1);
  double origin[3];
  brain->TransformContinuousIndexToPhysicalPoint(shift, shift, shift, origin);
  coarse->SetOrigin(origin);
  coarse->SetDirectionMatrix(brain->GetDirectionMatrix());
  vtkNew<vtkFloatArray> values;
  values->SetName(vtkDeformationIO::ScalarArrayName());
  values->SetNumberOfTuples(static_cast<vtkIdType>(out[0]) * out[1] * out[2]);
  vtkDataArray* fine = brain->GetPointData()->GetScalars();
  vtkIdType id = 0;
  for (int k = 0; k < out[2]; ++k)
    for (int j = 0; j < out[1]; ++j)
      for (int i = 0; i < out[0]; ++i)
      {
        double sum = 0.0;
        for (int c = 0; c < factor; ++c)
          for (int b = 0; b < factor; ++b)
            for (int a = 0; a < factor; ++a)
            {
              int ijk[3] = { i * factor + a, j * factor + b, k * factor + c };
              sum += fine->GetComponent(brain->ComputePointId(ijk), 0);
            }
        values->SetValue(id++, static_cast<float>(sum / (factor * factor * factor)));
      }
  coarse->GetPointData()->SetScalars(values);
  return coarse;
}

/// Trilinear sample of the scalar at a continuous index; 0 outside.
double Sample(vtkImageData* image, const double index[3])
{
  int dimensions[3];
  image->GetDimensions(dimensions);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  int base[3];
  double weight[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(index[axis] >= 0.0 && index[axis] <= dimensions[axis] - 1))
    {
      return 0.0;
    }
    base[axis] = std::min(static_cast<int>(index[axis]), dimensions[axis] - 2);
    weight[axis] = index[axis] - base[axis];
  }
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    int ijk[3];
    double w = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const int step = (corner >> axis) & 1;
      ijk[axis] = base[axis] + step;
      w *= step ? weight[axis] : 1.0 - weight[axis];
    }
    sum += w * values->GetComponent(image->ComputePointId(ijk), 0);
  }
  return sum;
}

bool Write(vtkImageData* image, const std::string& path, const std::string& array = "")
{
  std::string error;
  if (!vtkDeformationIO::Write(image, path, error, array))
  {
    std::cerr << "WarpBrain: " << error << "\n";
    return false;
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  if (argc != 4 && argc != 5)
  {
    std::cerr << "usage: WarpBrain BRAIN.nii.gz SPACING_MM OUT_DIR [EXTRACTED.nii.gz]\n";
    return 2;
  }
  std::string error;
  vtkSmartPointer<vtkImageData> brain = vtkDeformationIO::Read(argv[1], error);
  if (!brain)
  {
    std::cerr << "WarpBrain: " << error << "\n";
    return 2;
  }
  const int factor = static_cast<int>(std::lround(std::atof(argv[2]) / brain->GetSpacing()[0]));
  if (factor < 1 || factor > 8)
  {
    std::cerr << "WarpBrain: a spacing of " << argv[2] << " mm is not 1 to 8 voxels of the brain\n";
    return 2;
  }
  vtkSmartPointer<vtkImageData> fixed = Downsample(brain, factor);
  const std::string directory = argv[3];

  vtkNew<vtkSyntheticDeformationSource> warp;
  warp->SetDimensions(fixed->GetDimensions());
  warp->SetSpacing(fixed->GetSpacing());
  warp->SetOrigin(fixed->GetOrigin());
  double direction[9];
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column)
      direction[3 * row + column] = fixed->GetDirectionMatrix()->GetElement(row, column);
  warp->SetDirectionMatrix(direction);
  std::ofstream blobs(directory + "/blobs.txt");
  blobs << "# name  centre (LPS mm)  growth sign  growth of the registration's field there\n";
  for (const Blob& blob : Blobs)
  {
    const double centre[3] = { -blob.CentreRAS[0], -blob.CentreRAS[1], blob.CentreRAS[2] };
    warp->AddPrimitive(blob.Type, centre, blob.Strength, FalloffRadius, nullptr);
    // T's det at the centre is 1 / det J_v; its growth is minus v's.
    const double factorAlongAxis =
      blob.Type == vtkSyntheticDeformationSource::SINK ? 1.0 - blob.Strength : 1.0 + blob.Strength;
    const double determinant = 1.0 / std::pow(factorAlongAxis, 3);
    const double growth = determinant < 1.0 ? determinant - 1.0 : 1.0 - 1.0 / determinant;
    blobs << blob.Name << " " << centre[0] << " " << centre[1] << " " << centre[2] << " "
          << (growth > 0.0 ? "+1" : "-1") << " " << growth << "\n";
  }
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const double length = std::sqrt(Translation[0] * Translation[0] +
    Translation[1] * Translation[1] + Translation[2] * Translation[2]);
  warp->AddPrimitive(vtkSyntheticDeformationSource::TRANSLATION, origin, length, 0.0, Translation);
  warp->Update();
  vtkImageData* truth = warp->GetOutput();
  vtkDataArray* v = truth->GetPointData()->GetVectors();

  auto moving = vtkSmartPointer<vtkImageData>::New();
  moving->CopyStructure(fixed);
  vtkNew<vtkFloatArray> values;
  values->SetName(vtkDeformationIO::ScalarArrayName());
  values->SetNumberOfTuples(fixed->GetNumberOfPoints());
  int dimensions[3];
  fixed->GetDimensions(dimensions);
  vtkIdType id = 0;
  for (int k = 0; k < dimensions[2]; ++k)
    for (int j = 0; j < dimensions[1]; ++j)
      for (int i = 0; i < dimensions[0]; ++i, ++id)
      {
        double x[3], u[3], index[3];
        fixed->TransformIndexToPhysicalPoint(i, j, k, x);
        v->GetTuple(id, u);
        const double pulled[3] = { x[0] + u[0], x[1] + u[1], x[2] + u[2] };
        fixed->TransformPhysicalPointToContinuousIndex(pulled, index);
        values->SetValue(id, static_cast<float>(Sample(fixed, index)));
      }
  moving->GetPointData()->SetScalars(values);

  if (!Write(fixed, directory + "/fixed.mha") || !Write(moving, directory + "/moving.mha") ||
    !Write(truth, directory + "/truth.vti"))
  {
    return 2;
  }
  if (argc == 5)
  {
    vtkSmartPointer<vtkImageData> extracted = vtkDeformationIO::Read(argv[4], error);
    if (!extracted)
    {
      std::cerr << "WarpBrain: " << error << "\n";
      return 2;
    }
    // Brain where more than half of a block is brain.
    vtkDataArray* inside = extracted->GetPointData()->GetScalars();
    for (vtkIdType id = 0; id < inside->GetNumberOfTuples(); ++id)
    {
      inside->SetComponent(id, 0, inside->GetComponent(id, 0) > 0.0 ? 1.0 : 0.0);
    }
    vtkSmartPointer<vtkImageData> mask = Downsample(extracted, factor);
    vtkDataArray* fraction = mask->GetPointData()->GetScalars();
    for (vtkIdType id = 0; id < fraction->GetNumberOfTuples(); ++id)
    {
      fraction->SetComponent(id, 0, fraction->GetComponent(id, 0) > 0.5 ? 1.0 : 0.0);
    }
    if (!Write(mask, directory + "/brain-mask.mha"))
    {
      return 2;
    }
  }
  std::cout << "wrote " << directory << "/fixed.mha, moving.mha, truth.vti, blobs.txt\n";
  return 0;
}
