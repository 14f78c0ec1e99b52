#include "TransformInputs.h"

#include "ProgressBar.h"

#include <vtkAbstractTransform.h>
#include <vtkDeformationMessageCapture.h>
#include <vtkDeformationTransformReader.h>
#include <vtkDeformationTransformSampler.h>
#include <vtkImageData.h>
#include <vtkNew.h>

#include <iostream>

namespace deformcast
{
namespace
{
/// antsApplyTransforms' "[FILE,1]" (or ",true"): the file, inverted.
std::pair<std::string, bool> ParseTransformFile(
  const std::string& value, const std::string& command)
{
  if (value.size() < 2 || value.front() != '[' || value.back() != ']')
  {
    return { value, false };
  }
  const size_t comma = value.rfind(',');
  const std::string flag =
    comma == std::string::npos ? "" : value.substr(comma + 1, value.size() - comma - 2);
  if (flag != "0" && flag != "1" && flag != "true" && flag != "false")
  {
    throw UsageError(command +
      ": option --transform needs FILE or [FILE,1] (antsApplyTransforms' "
      "inverse), not '" +
      value + "'");
  }
  return { value.substr(1, comma - 1), flag == "1" || flag == "true" };
}

std::string ListFiles(const std::vector<std::string>& values)
{
  std::string files;
  for (size_t i = 0; i < values.size(); ++i)
  {
    files += (i ? " then '" : "'") + values[i] + "'";
  }
  return files;
}
}

std::vector<OptionSpec> TransformSpecs()
{
  return {
    { "--transform", "FILE",
      "a transform a registration tool wrote, instead of --field: elastix "
      "TransformParameters.N.txt, "
      "ITK .tfm/.txt/.h5, ANTs .mat, a warp field; repeat it for a chain, taken as "
      "antsApplyTransforms takes its -t list (a point goes through them in the order given); "
      "[FILE,1] inverts a linear one (default none)" },
    { "--reference", "IMAGE",
      "the grid to sample the transform on (default: the one the files name: elastix's fixed "
      "image, a field's grid, or a B-spline's domain at a quarter of its node spacing)" },
    { "--nonlinear-only", "",
      "leave the transform's linear pieces out: the warp's det J without the affine's global "
      "scaling (tensor-based morphometry)" },
  };
}

vtkAbstractTransform* TransformInput::Transform() const
{
  return this->Reader ? this->Reader->GetTransform() : nullptr;
}

void TransformInput::NoteGrid(const std::string& command) const
{
  if (this->GridFromFiles)
  {
    std::cerr << "deformcast: " << command << ": on " << this->GridName
              << "; --reference IMAGE chooses another grid\n";
  }
}

TransformInput ReadTransformInput(const ParsedOptions& options, const std::string& command)
{
  TransformInput input;
  const std::vector<std::string> values = options.GetAll("--transform");
  for (const char* option : { "--reference", "--nonlinear-only" })
  {
    if (values.empty() && options.Has(option))
    {
      throw UsageError(command + ": option " + option + " needs --transform");
    }
  }
  if (values.empty())
  {
    return input;
  }
  if (options.Has("--field"))
  {
    throw UsageError(command + ": give --field FILE or --transform FILE, not both");
  }
  input.Files = ListFiles(values);
  input.Reader = vtkSmartPointer<vtkDeformationTransformReader>::New();
  input.Reader->SetNonlinearOnly(options.Has("--nonlinear-only"));
  for (const std::string& value : values)
  {
    const auto [file, invert] = ParseTransformFile(value, command);
    input.Reader->AddFileName(file.c_str(), invert);
  }
  {
    ProgressBar progress("reading " + input.Files);
    if (!input.Reader->Update())
    {
      throw UsageError(command + ": " + input.Reader->GetErrorMessage());
    }
  }
  for (int i = 0; i < input.Reader->GetNumberOfWarnings(); ++i)
  {
    std::cerr << "deformcast: warning: " << input.Reader->GetWarning(i) << "\n";
  }
  if (options.Has("--reference"))
  {
    input.Grid = vtkSmartPointer<vtkImageData>::New();
    input.Grid->CopyStructure(ReadInput(options, options.Get("--reference"), command));
    input.GridName = "the grid of '" + options.Get("--reference") + "'";
    return input;
  }
  input.Grid = input.Reader->GetReferenceGrid();
  if (!input.Grid)
  {
    throw UsageError(command + ": " + input.Files +
      " name no grid to sample on (linear transforms alone): give --reference IMAGE");
  }
  input.GridName = input.Reader->GetReferenceGridDescription();
  input.GridFromFiles = true;
  return input;
}

vtkSmartPointer<vtkImageData> SampleTransform(
  const TransformInput& input, const std::string& command, const std::string& why)
{
  vtkNew<vtkDeformationTransformSampler> sampler;
  sampler->SetInputData(input.Grid);
  sampler->SetTransform(input.Transform());
  int size[3];
  input.Grid->GetDimensions(size);
  std::cerr << "deformcast: " << command << ": " << input.Files
            << " sampled once onto a dense field on " << input.GridName << ", " << size[0] << " x "
            << size[1] << " x " << size[2] << " points, " << why << "\n";
  vtkDeformationMessageCapture capture;
  ProgressBar progress("sampling the transform");
  progress.Observe(sampler);
  sampler->Update();
  if (capture.HasError())
  {
    throw UsageError(command + ": " + input.Files + ": " + capture.GetFirstMessage());
  }
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->ShallowCopy(sampler->GetOutput());
  return field;
}
}
