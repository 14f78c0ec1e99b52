#include "vtkDeformationStatistics.h"

#include "DeformationDigitalJacobians.h"
#include "DeformationFieldValues.h"
#include "DeformationGrid.h"
#include "vtkDeformationMeasures.h"

#include "vtkAbstractTransform.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkDeformationStatistics);

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();

const char* const Columns[] = { "voxels", "volume_mm3", "det_min", "det_max", "det_mean", "det_std",
  "det_p01", "det_p50", "det_p99", "folds_central", "folds_central_percent", "folds_digital",
  "folds_digital_percent", "ndv", "ndv_mm3", "ndv_percent", "sdlogj", "sdlogj_excluded",
  "sdlogj_l2r", "volume_change_mm3", "volume_change_percent", "nonfinite" };
constexpr int ColumnCount = sizeof(Columns) / sizeof(Columns[0]);

/// Mean and sum of squared deviations, merged over threads (Chan et al.).
struct Moments
{
  double Count = 0.0;
  double Mean = 0.0;
  double Squares = 0.0;

  void Add(double value)
  {
    this->Count += 1.0;
    const double delta = value - this->Mean;
    this->Mean += delta / this->Count;
    this->Squares += delta * (value - this->Mean);
  }

  void Merge(const Moments& other)
  {
    if (other.Count == 0.0)
    {
      return;
    }
    const double count = this->Count + other.Count;
    const double delta = other.Mean - this->Mean;
    this->Mean += delta * other.Count / count;
    this->Squares += other.Squares + delta * delta * this->Count * other.Count / count;
    this->Count = count;
  }

  double Deviation() const
  {
    return this->Count > 0.0 ? std::sqrt(this->Squares / this->Count) : NaN;
  }
};

/// What the per-voxel pass sums for one region.
struct Sums
{
  vtkIdType DigitalFolds = 0;
  double NonDiffeomorphicVolume = 0.0;
  Moments Learn2Reg;

  void Merge(const Sums& other)
  {
    this->DigitalFolds += other.DigitalFolds;
    this->NonDiffeomorphicVolume += other.NonDiffeomorphicVolume;
    this->Learn2Reg.Merge(other.Learn2Reg);
  }
};

/// Numpy's default percentile of @a values (reordered), NaN for none.
double Percentile(std::vector<float>& values, double percent)
{
  if (values.empty())
  {
    return NaN;
  }
  const double position = percent / 100.0 * static_cast<double>(values.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  std::nth_element(values.begin(), values.begin() + below, values.end());
  const double low = values[below];
  if (below + 1 >= values.size())
  {
    return low;
  }
  const double high = *std::min_element(values.begin() + below + 1, values.end());
  return low + (position - static_cast<double>(below)) * (high - low);
}

/// One region: its voxels, the finite values of det J there, and the sums
/// of the per-voxel pass.
struct Region
{
  std::string Name;
  int Label = -1;
  vtkIdType Voxels = 0;
  std::vector<float> Determinants;
  Sums PerVoxel;
};

/// The one-component image @a image on @a field's grid as whole numbers:
/// as it is where the grids agree, else nearest-neighbour (0 outside it),
/// with @a resampled set. False, with @a problem, for an image that has no
/// such values.
bool OnFieldGrid(vtkImageData* image, vtkImageData* field, const std::string& what,
  std::vector<int>& values, bool& resampled, std::string& problem)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 1 ||
    scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    problem = "the " + what + " has no 1-component point scalars";
    return false;
  }
  const std::string gridProblem = deformcast::DescribeGridProblem(image);
  if (!gridProblem.empty())
  {
    problem = "the " + what + ": " + gridProblem;
    return false;
  }
  for (vtkIdType id = 0; id < scalars->GetNumberOfTuples(); ++id)
  {
    const double value = scalars->GetComponent(id, 0);
    if (!(std::abs(value) <= std::numeric_limits<int>::max()) || value != std::round(value))
    {
      problem = "the " + what + " holds " + std::to_string(value) + ", not a whole number";
      return false;
    }
  }
  resampled = !vtkDeformationStatistics::IsOnGridOf(image, field);
  const int* extent = image->GetExtent();
  const vtkIdType points = field->GetNumberOfPoints();
  values.resize(points);
  vtkSMPTools::For(0, points,
    [&](vtkIdType first, vtkIdType end)
    {
      for (vtkIdType id = first; id < end; ++id)
      {
        vtkIdType source = id;
        if (resampled)
        {
          double x[3], index[3];
          field->GetPoint(id, x);
          image->TransformPhysicalPointToContinuousIndex(x, index);
          int ijk[3];
          for (int axis = 0; axis < 3 && source >= 0; ++axis)
          {
            ijk[axis] = static_cast<int>(std::lround(index[axis]));
            source =
              ijk[axis] >= extent[2 * axis] && ijk[axis] <= extent[2 * axis + 1] ? source : -1;
          }
          source = source >= 0 ? image->ComputePointId(ijk) : -1;
        }
        values[id] = source >= 0 ? static_cast<int>(scalars->GetComponent(source, 0)) : 0;
      }
    });
  return true;
}

/// Learn2Reg's det J at voxel (i, j, k), 2 or more from every face.
template <typename T>
double Learn2RegDeterminant(
  const T* values, const deformcast::Grid& grid, const glm::dmat3& toIndex, int i, int j, int k)
{
  const auto u = [&](int a, int b, int c)
  { return toIndex * deformcast::ReadTuple(values, grid.Tuple(a, b, c)); };
  return glm::determinant(
    glm::dmat3(glm::dvec3(1.0, 0.0, 0.0) + 0.5 * (u(i + 1, j, k) - u(i - 1, j, k)),
      glm::dvec3(0.0, 1.0, 0.0) + 0.5 * (u(i, j + 1, k) - u(i, j - 1, k)),
      glm::dvec3(0.0, 0.0, 1.0) + 0.5 * (u(i, j, k + 1) - u(i, j, k - 1))));
}

/// The table's row of @a region, voxels of @a voxelVolume mm^3.
std::vector<double> RowOf(Region& region, double voxelVolume)
{
  std::vector<float>& values = region.Determinants;
  const double voxels = static_cast<double>(region.Voxels);
  const double finite = static_cast<double>(values.size());
  Moments determinant, logarithm;
  double smallest = NaN, largest = NaN, change = 0.0;
  vtkIdType centralFolds = region.Voxels - static_cast<vtkIdType>(values.size());
  for (double value : values)
  {
    determinant.Add(value);
    smallest = std::isnan(smallest) ? value : std::min(smallest, value);
    largest = std::isnan(largest) ? value : std::max(largest, value);
    change += value - 1.0;
    centralFolds += value <= 0.0;
    if (value > 0.0)
    {
      logarithm.Add(std::log(value));
    }
  }
  const double percentOf = voxels > 0.0 ? 100.0 / voxels : NaN;
  const Sums& sums = region.PerVoxel;
  return { voxels, voxels * voxelVolume, smallest, largest, finite > 0.0 ? determinant.Mean : NaN,
    determinant.Deviation(), Percentile(values, 1.0), Percentile(values, 50.0),
    Percentile(values, 99.0), static_cast<double>(centralFolds), centralFolds * percentOf,
    static_cast<double>(sums.DigitalFolds), sums.DigitalFolds * percentOf,
    sums.NonDiffeomorphicVolume, sums.NonDiffeomorphicVolume * voxelVolume,
    sums.NonDiffeomorphicVolume * percentOf, logarithm.Deviation(), voxels - logarithm.Count,
    sums.Learn2Reg.Deviation(), finite > 0.0 ? change * voxelVolume : NaN,
    finite > 0.0 ? 100.0 * change / finite : NaN, voxels - finite };
}

/// The table's columns: the region's name, its label, one per statistic.
struct TableColumns
{
  vtkStringArray* Names = nullptr;
  vtkIntArray* Labels = nullptr;
  std::vector<vtkDoubleArray*> Values;
};

TableColumns AddColumns(vtkTable* output)
{
  TableColumns columns;
  vtkNew<vtkStringArray> names;
  vtkNew<vtkIntArray> labels;
  names->SetName("region");
  labels->SetName("label");
  output->AddColumn(names);
  output->AddColumn(labels);
  columns.Names = names;
  columns.Labels = labels;
  for (const char* name : Columns)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    output->AddColumn(column);
    columns.Values.push_back(column);
  }
  return columns;
}

/// Each voxel's regions: region 0 (the whole field, or the mask) where
/// InWhole, and its label's region (-1 for none; no labels: empty).
struct VoxelRegions
{
  std::vector<unsigned char> InWhole;
  std::vector<int> LabelRegion;

  std::array<int, 2> Of(vtkIdType id) const
  {
    return { this->InWhole[id] ? 0 : -1, this->LabelRegion.empty() ? -1 : this->LabelRegion[id] };
  }
};

/// The regions (the whole field or the mask, then one per label of
/// @a labelMap in order) and each voxel's. False, with @a problem, for a
/// mask or label map that cannot be read on the field's grid or a mask that
/// selects nothing; @a warnings say what was resampled.
bool AssignRegions(vtkImageData* field, vtkImageData* mask, vtkImageData* labelMap,
  std::vector<Region>& regions, VoxelRegions& voxels, std::string& problem,
  std::vector<std::string>& warnings)
{
  std::vector<int> inMask, labelOf;
  for (auto [image, what, values] :
    { std::make_tuple(mask, "mask", &inMask), std::make_tuple(labelMap, "label map", &labelOf) })
  {
    bool resampled = false;
    if (image && !OnFieldGrid(image, field, what, *values, resampled, problem))
    {
      return false;
    }
    if (image && resampled)
    {
      warnings.push_back(
        std::string("The ") + what + "'s grid is not the field's: resampled nearest-neighbour.");
    }
  }
  if (mask && std::none_of(inMask.begin(), inMask.end(), [](int value) { return value != 0; }))
  {
    problem = "the mask selects no voxel of the field";
    return false;
  }
  regions.assign(1, Region());
  regions[0].Name = mask ? "mask" : "whole";
  std::map<int, int> regionOfLabel;
  for (int label : labelOf)
  {
    regionOfLabel.emplace(label, 0);
  }
  regionOfLabel.erase(0);
  for (auto& [label, region] : regionOfLabel)
  {
    region = static_cast<int>(regions.size());
    regions.emplace_back();
    regions.back().Name = "label " + std::to_string(label);
    regions.back().Label = label;
  }
  const vtkIdType points = field->GetNumberOfPoints();
  voxels.InWhole.assign(points, 1);
  for (vtkIdType id = 0; id < points; ++id)
  {
    voxels.InWhole[id] = inMask.empty() || inMask[id] != 0;
    if (!labelOf.empty())
    {
      labelOf[id] = labelOf[id] != 0 && voxels.InWhole[id] ? regionOfLabel[labelOf[id]] : -1;
    }
  }
  voxels.LabelRegion.swap(labelOf);
  return true;
}

/// Each region's voxel count and the finite values of det J there.
void GatherDeterminants(
  vtkDataArray* determinant, const VoxelRegions& voxels, std::vector<Region>& regions)
{
  for (vtkIdType id = 0; id < static_cast<vtkIdType>(voxels.InWhole.size()); ++id)
  {
    const double value = determinant->GetComponent(id, 0);
    for (int index : voxels.Of(id))
    {
      if (index >= 0)
      {
        ++regions[index].Voxels;
        if (std::isfinite(value))
        {
          regions[index].Determinants.push_back(static_cast<float>(value));
        }
      }
    }
  }
}

/// The digital stencils and Learn2Reg's det J, voxel by voxel, threaded,
/// summed into each region's PerVoxel; @a progress(fraction done) from this
/// thread.
void GatherPerVoxel(vtkDataArray* displacement, vtkImageData* field, const VoxelRegions& voxels,
  std::vector<Region>& regions, const std::function<void(double)>& progress)
{
  const deformcast::Grid grid = deformcast::MakeGrid(field);
  const glm::dmat3 toIndex = glm::inverse(deformcast::IndexToPhysical(field));
  vtkSMPThreadLocal<std::vector<Sums>> local;
  deformcast::RunOnRawValues(displacement,
    [&](const auto* values)
    {
      const deformcast::DigitalStencils<std::decay_t<decltype(*values)>> stencils(
        values, grid, toIndex);
      // In slabs, so that progress is reported from this thread.
      const vtkIdType rows = static_cast<vtkIdType>(grid.Size[1]) * grid.Size[2];
      const vtkIdType slab = std::max<vtkIdType>(1, rows / 20);
      for (vtkIdType firstOfSlab = 0; firstOfSlab < rows; firstOfSlab += slab)
      {
        progress(static_cast<double>(firstOfSlab) / rows);
        vtkSMPTools::For(firstOfSlab, std::min(rows, firstOfSlab + slab),
          [&](vtkIdType firstRow, vtkIdType endRow)
          {
            std::vector<Sums>& sums = local.Local();
            sums.resize(regions.size());
            for (vtkIdType row = firstRow; row < endRow; ++row)
            {
              const int j = static_cast<int>(row % grid.Size[1]);
              const int k = static_cast<int>(row / grid.Size[1]);
              const bool interiorRow =
                j >= 2 && j < grid.Size[1] - 2 && k >= 2 && k < grid.Size[2] - 2;
              for (int i = 0; i < grid.Size[0]; ++i)
              {
                const std::array<int, 2> in = voxels.Of(grid.Tuple(i, j, k));
                if (in[0] < 0 && in[1] < 0)
                {
                  continue;
                }
                const deformcast::DigitalVoxel digital =
                  deformcast::ClassifyDigital(stencils.At(i, j, k));
                const bool interior = interiorRow && i >= 2 && i < grid.Size[0] - 2;
                const double logarithm = interior
                  ? std::log(std::clamp(
                      Learn2RegDeterminant(values, grid, toIndex, i, j, k) + 3.0, 1e-9, 1e9))
                  : 0.0;
                for (int index : in)
                {
                  if (index >= 0)
                  {
                    sums[index].DigitalFolds += digital.Folded;
                    sums[index].NonDiffeomorphicVolume += digital.NonDiffeomorphicVolume;
                    if (interior)
                    {
                      sums[index].Learn2Reg.Add(logarithm);
                    }
                  }
                }
              }
            }
          });
      }
    });
  for (std::vector<Sums>& sums : local)
  {
    sums.resize(regions.size());
    for (size_t index = 0; index < regions.size(); ++index)
    {
      regions[index].PerVoxel.Merge(sums[index]);
    }
  }
}

/// One row per region, voxels of @a field's volume.
void WriteRows(std::vector<Region>& regions, vtkImageData* field, const TableColumns& columns)
{
  const double voxelVolume = std::abs(glm::determinant(deformcast::IndexToPhysical(field)));
  for (Region& region : regions)
  {
    columns.Names->InsertNextValue(region.Name);
    columns.Labels->InsertNextValue(region.Label);
    const std::vector<double> row = RowOf(region, voxelVolume);
    for (int column = 0; column < ColumnCount; ++column)
    {
      columns.Values[column]->InsertNextValue(row[column]);
    }
    std::vector<float>().swap(region.Determinants);
  }
}
}

int vtkDeformationStatistics::GetNumberOfStatisticColumns()
{
  return ColumnCount;
}

const char* vtkDeformationStatistics::GetStatisticColumnName(int column)
{
  return column >= 0 && column < ColumnCount ? Columns[column] : nullptr;
}

bool vtkDeformationStatistics::IsOnGridOf(vtkImageData* image, vtkImageData* field)
{
  int fieldExtent[6], extent[6];
  field->GetExtent(fieldExtent);
  image->GetExtent(extent);
  bool same = std::equal(extent, extent + 6, fieldExtent);
  const double* spacing = field->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    same = same &&
      std::abs(image->GetOrigin()[axis] - field->GetOrigin()[axis]) <= 1e-6 * spacing[axis] &&
      std::abs(image->GetSpacing()[axis] - spacing[axis]) <= 1e-6 * spacing[axis];
  }
  for (int entry = 0; entry < 9; ++entry)
  {
    same = same &&
      std::abs(image->GetDirectionMatrix()->GetData()[entry] -
        field->GetDirectionMatrix()->GetData()[entry]) <= 1e-9;
  }
  return same;
}

vtkDeformationStatistics::vtkDeformationStatistics()
{
  this->SetNumberOfInputPorts(3);
}

vtkDeformationStatistics::~vtkDeformationStatistics() = default;

int vtkDeformationStatistics::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkDeformationStatistics::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Each input whole: a mask or label map on another grid has an extent of
  // its own, which the field's must not replace. Whole on every piece too:
  // a producer that can produce sub-extents cuts UPDATE_EXTENT into the
  // requested piece (VTK 7 and later), so a distributed request (ParaView's
  // ranks) would give each rank the statistics of its piece alone.
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    if (vtkInformation* info = inputVector[port]->GetInformationObject(0))
    {
      if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
          info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      }
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    }
  }
  return 1;
}

int vtkDeformationStatistics::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* field = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* mask = vtkImageData::GetData(inputVector[1], 0);
  vtkImageData* labelMap = vtkImageData::GetData(inputVector[2], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  // Piece 0 holds the table, any other piece its columns without rows: each
  // piece is given the whole field (RequestUpdateExtent), and ParaView asks
  // each rank for its piece and concatenates the pieces' rows (in the
  // spreadsheet view, the data information), which would show every row
  // once per rank.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    AddColumns(output);
    return 1;
  }

  // det J, and the checks of the field, as the measures make them.
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(field);
  measures->SetTransform(this->Transform);
  measures->ComputeMagnitudeOff();
  measures->ComputeGrowthOff();
  measures->ComputeFoldMaskOff();
  measures->Update();
  vtkDataArray* determinant =
    measures->GetOutput()->GetPointData()->GetArray(vtkDeformationMeasures::DeterminantArrayName());
  // The field's, or with a transform its sampling on the field's grid.
  vtkDataArray* displacement = deformcast::FindDisplacement(measures->GetOutput()->GetPointData());
  if (measures->GetErrorCode() != 0 || !determinant || !displacement)
  {
    vtkErrorMacro("Cannot compute the statistics: the field is not one the measures take.");
    return 0;
  }
  this->UpdateProgress(0.1);

  std::vector<Region> regions;
  VoxelRegions voxels;
  std::string problem;
  std::vector<std::string> warnings;
  if (!AssignRegions(field, mask, labelMap, regions, voxels, problem, warnings))
  {
    vtkErrorMacro("Cannot compute the statistics: " << problem << ".");
    return 0;
  }
  for (const std::string& warning : warnings)
  {
    vtkWarningMacro(<< warning);
  }
  GatherDeterminants(determinant, voxels, regions);
  GatherPerVoxel(displacement, field, voxels, regions,
    [this](double fraction) { this->UpdateProgress(0.2 + 0.8 * fraction); });
  WriteRows(regions, field, AddColumns(output));
  return 1;
}

void vtkDeformationStatistics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Transform: " << this->Transform.Get() << "\n";
}

void vtkDeformationStatistics::SetTransform(vtkAbstractTransform* transform)
{
  if (this->Transform != transform)
  {
    this->Transform = transform;
    this->Modified();
  }
}

vtkAbstractTransform* vtkDeformationStatistics::GetTransform()
{
  return this->Transform;
}

vtkMTimeType vtkDeformationStatistics::GetMTime()
{
  const vtkMTimeType time = this->Superclass::GetMTime();
  return this->Transform ? std::max(time, this->Transform->GetMTime()) : time;
}
