#include "DeformationVectorConventions.h"

#include "DeformationGrid.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <sstream>

namespace
{
using Frame = vtkDeformationIO::VectorFrame;

/// NIfTI's world is RAS, DeformCast's LPS: x and y change sign.
const glm::dmat3 RasToLps(
  glm::dvec3(-1.0, 0.0, 0.0), glm::dvec3(0.0, -1.0, 0.0), glm::dvec3(0.0, 0.0, 1.0));

constexpr int IntentDisplacementVector = 1006;
constexpr int IntentVector = 1007;
constexpr int FNIRTDisplacementField = 2006;

/// NiftyReg's transformation kinds, its intent_p1 in an NREG_TRANS file.
enum NiftyRegKind
{
  NiftyRegDeformationField = 0,
  NiftyRegDisplacementField = 1,
  NiftyRegSplineGrid = 2,
  NiftyRegDeformationVelocityField = 3,
  NiftyRegDisplacementVelocityField = 4,
  NiftyRegSplineVelocityGrid = 5,
  NiftyRegLinearSplineGrid = 6
};

std::string FSLCoefficientName(int intent)
{
  switch (intent)
  {
    case 2007:
      return "FSL_CUBIC_SPLINE_COEFFICIENTS";
    case 2008:
      return "FSL_DCT_COEFFICIENTS";
    case 2009:
      return "FSL_QUADRATIC_SPLINE_COEFFICIENTS";
    case 2016:
      return "FSL_TOPUP_CUBIC_SPLINE_COEFFICIENTS";
    case 2017:
      return "FSL_TOPUP_QUADRATIC_SPLINE_COEFFICIENTS";
    default:
      return "";
  }
}

/// Why a NiftyReg file of @a kind holds no displacements; empty when it does.
std::string NiftyRegProblem(double kind, bool splineGrid)
{
  if (kind == NiftyRegDeformationField || kind == NiftyRegDisplacementField ||
    (kind == NiftyRegSplineGrid && splineGrid))
  {
    return "";
  }
  if (kind == NiftyRegSplineGrid)
  {
    return "a NiftyReg control-point grid (NREG_TRANS, intent_p1 2), not a displacement field: "
           "read it as a transform (--transform FILE)";
  }
  const bool velocity = kind == NiftyRegDeformationVelocityField ||
    kind == NiftyRegDisplacementVelocityField || kind == NiftyRegSplineVelocityGrid;
  const bool grid = kind == NiftyRegSplineGrid || kind == NiftyRegLinearSplineGrid ||
    kind == NiftyRegSplineVelocityGrid;
  std::ostringstream text;
  text << "a NiftyReg " << (velocity ? "velocity " : "")
       << (grid          ? "control-point grid"
              : velocity ? "field"
                         : "transformation")
       << " (NREG_TRANS, "
       << "intent_p1 " << kind << "), not a displacement field: convert it with "
       << "'reg_transform -ref REFERENCE -disp FILE FIELD.nii.gz'";
  return text.str();
}

/**
 * FSL's scaled-voxel displacements to LPS: to file voxels (x reversed for
 * neurological storage, divided by |pixdim|), to VTK's voxels (k reversed
 * where VTK reversed the slices), to LPS through the grid.
 */
glm::dmat3 FSLScaledVoxelToLps(const deformcast::NIfTIVectorHeader& header, vtkImageData* image)
{
  const double fileDeterminant = image->GetDirectionMatrix()->Determinant() * header.QFac;
  const double xOrder = fileDeterminant > 0.0 ? -1.0 : 1.0;
  const glm::dmat3 toVoxels(glm::dvec3(xOrder / std::abs(header.PixDim[0]), 0.0, 0.0),
    glm::dvec3(0.0, 1.0 / std::abs(header.PixDim[1]), 0.0),
    glm::dvec3(0.0, 0.0, header.QFac / std::abs(header.PixDim[2])));
  return deformcast::IndexToPhysical(image) * toVoxels;
}

template <typename Output>
void Convert(vtkDataArray* input, Output* output, const deformcast::VectorConvention& convention,
  vtkImageData* image)
{
  const deformcast::AffineMap indexToPhysical =
    deformcast::AffineMapFromRowMajor(image->GetIndexToPhysicalMatrix()->GetData());
  const deformcast::Grid grid = deformcast::MakeGrid(image);
  const int* extent = image->GetExtent();
  vtkSMPTools::For(0, input->GetNumberOfTuples(),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType id = begin; id < end; ++id)
      {
        double v[3];
        input->GetTuple(id, v);
        glm::dvec3 u = convention.Linear * glm::dvec3(v[0], v[1], v[2]);
        if (convention.Positions)
        {
          const glm::dvec3 index(static_cast<double>(extent[0] + id % grid.RowStride),
            static_cast<double>(extent[2] + (id % grid.SliceStride) / grid.RowStride),
            static_cast<double>(extent[4] + id / grid.SliceStride));
          u -= indexToPhysical(index);
        }
        const typename Output::ValueType values[3] = { static_cast<typename Output::ValueType>(u.x),
          static_cast<typename Output::ValueType>(u.y),
          static_cast<typename Output::ValueType>(u.z) };
        output->SetTypedTuple(id, values);
      }
    });
}

template <typename Output>
vtkSmartPointer<vtkDataArray> Converted(
  vtkDataArray* input, const deformcast::VectorConvention& convention, vtkImageData* image)
{
  auto output = vtkSmartPointer<Output>::New();
  output->SetName(input->GetName());
  output->SetNumberOfComponents(3);
  output->SetNumberOfTuples(input->GetNumberOfTuples());
  Convert(input, output.Get(), convention, image);
  return output;
}
}

namespace deformcast
{
bool VectorConvention::IsIdentity() const
{
  return !this->Positions && this->Linear == glm::dmat3(1.0);
}

VectorConvention ConventionOfFrame(vtkDeformationIO::VectorFrame frame)
{
  VectorConvention convention;
  if (frame == Frame::RAS)
  {
    convention.Linear = RasToLps;
  }
  return convention;
}

bool ChooseNIfTIVectorConvention(const NIfTIVectorHeader& header, vtkImageData* image,
  vtkDeformationIO::VectorFrame frame, bool splineGrid, VectorConvention& convention,
  std::vector<std::string>& warnings, std::string& problem)
{
  const int intent = header.IntentCode;
  const std::string coefficients = FSLCoefficientName(intent);
  if (!coefficients.empty())
  {
    problem = "intent " + std::to_string(intent) + " (" + coefficients +
      ") holds FSL coefficients, not a displacement field: convert it with "
      "'fnirtfileutils --in=FILE --ref=REFERENCE --out=FIELD'";
    return false;
  }
  const bool niftyReg = intent == IntentVector && header.IntentName == "NREG_TRANS";
  if (niftyReg)
  {
    problem = NiftyRegProblem(header.IntentP1, splineGrid);
    if (!problem.empty())
    {
      return false;
    }
  }
  convention = ConventionOfFrame(Frame::RAS);
  convention.Positions =
    (niftyReg &&
      (header.IntentP1 == NiftyRegDeformationField || header.IntentP1 == NiftyRegSplineGrid)) ||
    (intent == IntentVector && header.IntentName == "Mapping");
  if (frame != Frame::FromHeader)
  {
    convention.Linear = ConventionOfFrame(frame).Linear;
  }
  else if (intent == FNIRTDisplacementField)
  {
    convention.Linear = FSLScaledVoxelToLps(header, image);
  }
  else if (intent == IntentVector && !niftyReg && !convention.Positions)
  {
    convention.Linear = ConventionOfFrame(Frame::LPS).Linear;
  }
  else if (intent != IntentDisplacementVector && intent != IntentVector)
  {
    convention.Linear = ConventionOfFrame(Frame::LPS).Linear;
    warnings.push_back("intent code " + std::to_string(intent) +
      " does not say the vectors' frame: read as ITK's LPS displacements (name the frame, "
      "e.g. --vector-frame ras, to say otherwise)");
  }
  return true;
}

vtkSmartPointer<vtkDataArray> ConvertVectors(
  vtkDataArray* vectors, vtkImageData* grid, const VectorConvention& convention)
{
  if (convention.IsIdentity())
  {
    return vectors;
  }
  return vectors->GetDataType() == VTK_DOUBLE ? Converted<vtkDoubleArray>(vectors, convention, grid)
                                              : Converted<vtkFloatArray>(vectors, convention, grid);
}
}
