// deformcast stats: the numbers registration evaluations report of a field
// (vtkDeformationStatistics), for the whole field or a mask and per label,
// as JSON or CSV.
#include "CommandLine.h"

#include "ProgressBar.h"
#include "TransformInputs.h"

#include <vtkDataArray.h>
#include <vtkDeformationMessageCapture.h>
#include <vtkDeformationStatistics.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace deformcast
{
namespace
{
std::vector<OptionSpec> MakeStatsOptions()
{
  std::vector<OptionSpec> specs = {
    { "--field", "FILE",
      "the displacement field: .vti, .mhd, .mha, .nii, .nii.gz (required, unless --transform)" },
    VectorFrameSpec(),
  };
  const std::vector<OptionSpec> transform = TransformSpecs();
  specs.insert(specs.end(), transform.begin(), transform.end());
  specs.insert(specs.end(),
    {
      { "--mask", "FILE", "only the voxels where this image is nonzero (default: every voxel)" },
      { "--labels", "FILE", "a label map: one row more for each nonzero label (default: none)" },
      { "--format", "json|csv", "JSON (default) or CSV, one row per line" },
      { "-o", "OUT", "where to write (default: standard output)" },
      { "--help", "", "show this help" },
    });
  return specs;
}

const std::vector<OptionSpec> StatsOptions = MakeStatsOptions();

const char* const Help =
  "Prints, for the whole field (or the mask) and for each label of the label map:\n"
  "  voxels, volume_mm3; det_min, det_max, det_mean, det_std, det_p01, det_p50, det_p99\n"
  "  (det J by the measures' central differences); folds_central(_percent) (det J <= 0);\n"
  "  folds_digital(_percent) (any of Liu et al.'s ten stencils <= 0); ndv, ndv_mm3,\n"
  "  ndv_percent (their non-diffeomorphic volume); sdlogj, sdlogj_excluded (std of\n"
  "  ln det J over det J > 0, and the voxels left out); sdlogj_l2r (Learn2Reg's: std of\n"
  "  log(clip(det J + 3)), its zero padding and 2-voxel crop); volume_change_mm3,\n"
  "  volume_change_percent; nonfinite. The README's \"Evaluation numbers\" defines each.\n"
  "A mask or label map on another grid is resampled nearest-neighbour, with a warning.\n"
  "With --transform, det J is the transform's own on the reference grid, and the\n"
  "stencils' numbers (digital folds, NDV, sdlogj_l2r) read u sampled on it.\n\n";

/// A number as JSON has it: integers without a point, NaN as null.
std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream text;
  text.precision(10);
  text << value;
  return text.str();
}

std::string JsonObject(vtkTable* table, vtkIdType row, const std::string& indent)
{
  std::ostringstream text;
  text << "{\n"
       << indent << "  \"region\": \"" << table->GetValueByName(row, "region").ToString() << "\"";
  for (int column = 0; column < vtkDeformationStatistics::GetNumberOfStatisticColumns(); ++column)
  {
    const char* name = vtkDeformationStatistics::GetStatisticColumnName(column);
    text << ",\n"
         << indent << "  \"" << name
         << "\": " << JsonNumber(table->GetValueByName(row, name).ToDouble());
  }
  text << "\n" << indent << "}";
  return text.str();
}

/// {"whole": {...}, "labels": {"1": {...}, ...}}; "whole" is the mask's row
/// where there is a mask (its "region" says which).
std::string Json(vtkTable* table)
{
  std::ostringstream text;
  text << "{\n  \"whole\": " << JsonObject(table, 0, "  ") << ",\n  \"labels\": {";
  for (vtkIdType row = 1; row < table->GetNumberOfRows(); ++row)
  {
    text << (row > 1 ? "," : "") << "\n    \"" << table->GetValueByName(row, "label").ToInt()
         << "\": " << JsonObject(table, row, "    ");
  }
  text << (table->GetNumberOfRows() > 1 ? "\n  " : "") << "}\n}\n";
  return text.str();
}

/// A header line, then one line per row; NaN is an empty cell.
std::string Csv(vtkTable* table)
{
  std::ostringstream text;
  text << "region,label";
  for (int column = 0; column < vtkDeformationStatistics::GetNumberOfStatisticColumns(); ++column)
  {
    text << "," << vtkDeformationStatistics::GetStatisticColumnName(column);
  }
  text << "\n";
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    text << table->GetValueByName(row, "region").ToString() << ","
         << table->GetValueByName(row, "label").ToInt();
    for (int column = 0; column < vtkDeformationStatistics::GetNumberOfStatisticColumns(); ++column)
    {
      const double value =
        table->GetValueByName(row, vtkDeformationStatistics::GetStatisticColumnName(column))
          .ToDouble();
      text << "," << (std::isfinite(value) ? JsonNumber(value) : "");
    }
    text << "\n";
  }
  return text.str();
}

/// The one-component image in @a path, for --mask or --labels, and in
/// @a warnings the note that it will be resampled (printed once the numbers
/// stand: bad input ends in its one line alone).
vtkSmartPointer<vtkImageData> ReadRegionImage(const ParsedOptions& options,
  const std::string& option, const std::string& what, vtkImageData* field,
  std::vector<std::string>& warnings)
{
  const std::string path = options.Get(option);
  vtkSmartPointer<vtkImageData> image = ReadInput(options, path, "stats");
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 1)
  {
    throw UsageError("stats: '" + path + "': a " + what + " needs one component per voxel");
  }
  if (!vtkDeformationStatistics::IsOnGridOf(image, field))
  {
    warnings.push_back("stats: '" + path + "': the " + what +
      " is not on the field's grid: resampled nearest-neighbour onto it");
  }
  return image;
}
}

int RunStats(const std::vector<std::string>& arguments)
{
  const ParsedOptions options("stats", StatsOptions, arguments);
  if (options.Has("--help"))
  {
    std::cout << "usage: deformcast stats (--field FILE | --transform FILE...) [--mask FILE] "
                 "[--labels FILE] "
                 "[--format json|csv] [-o OUT]\n\n"
              << Help << DescribeOptions(StatsOptions);
    return 0;
  }
  if (!options.Has("--field") && !options.Has("--transform"))
  {
    throw UsageError("stats: missing --field FILE (or --transform FILE)");
  }
  const bool csv = options.GetChoice("--format", { { "json", 0 }, { "csv", 1 } }) == 1;
  const TransformInput transform = ReadTransformInput(options, "stats");
  const std::string fieldPath = options.Get("--field");
  vtkSmartPointer<vtkImageData> field =
    transform ? transform.Grid : ReadInput(options, fieldPath, "stats");
  if (!transform)
  {
    field->GetPointData()->SetVectors(FindDisplacement(field, fieldPath, "stats"));
  }
  vtkNew<vtkDeformationStatistics> statistics;
  statistics->SetInputData(field);
  statistics->SetTransform(transform.Transform());
  std::string blame = transform ? transform.Files : "'" + fieldPath + "'";
  std::vector<std::string> warnings;
  if (options.Has("--mask"))
  {
    statistics->SetMaskData(ReadRegionImage(options, "--mask", "mask", field, warnings));
    blame += " with the mask '" + options.Get("--mask") + "'";
  }
  if (options.Has("--labels"))
  {
    statistics->SetLabelsData(ReadRegionImage(options, "--labels", "label map", field, warnings));
    blame += " with the label map '" + options.Get("--labels") + "'";
  }
  {
    vtkDeformationMessageCapture capture;
    ProgressBar progress("statistics");
    progress.Observe(statistics);
    statistics->Update();
    if (capture.HasError())
    {
      throw UsageError("stats: " + blame + ": " + capture.GetFirstMessage());
    }
  }
  for (const std::string& warning : warnings)
  {
    std::cerr << "deformcast: warning: " << warning << "\n";
  }
  transform.NoteGrid("stats");
  const std::string text = csv ? Csv(statistics->GetOutput()) : Json(statistics->GetOutput());
  if (!options.Has("-o"))
  {
    std::cout << text;
    return 0;
  }
  const std::string output = options.Get("-o");
  std::ofstream file(output, std::ios::binary);
  file << text;
  file.close();
  if (!file)
  {
    std::remove(output.c_str());
    throw UsageError("stats: cannot write '" + output + "'");
  }
  std::cout << "wrote " << output << "\n";
  return 0;
}
}
