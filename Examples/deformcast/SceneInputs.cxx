#include "SceneInputs.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSyntheticDeformationSource.h>
#include <vtkSyntheticKneeSource.h>

#include <cstdlib>

namespace deformcast
{
vtkSmartPointer<vtkImageData> LoadPresetField(const std::string& preset, const std::string& command)
{
  vtkNew<vtkSyntheticDeformationSource> source;
  if (!source->ApplyPreset(preset))
  {
    std::string names;
    for (const std::string& name : vtkSyntheticDeformationSource::GetPresetNames())
    {
      names += (names.empty() ? "" : ", ") + name;
    }
    throw UsageError(command + ": unknown preset '" + preset + "' (presets: " + names + ")");
  }
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkImageData> LoadAnatomy(const ParsedOptions& options, const std::string& command)
{
  if (!options.Has("--scalar"))
  {
    if (options.Get("--preset", "") != "knee")
    {
      return nullptr;
    }
    vtkNew<vtkSyntheticKneeSource> knee;
    knee->Update();
    return knee->GetOutput();
  }
  const std::string path = options.Get("--scalar");
  vtkSmartPointer<vtkImageData> scalar = ReadInput(options, path, command);
  vtkDataArray* values = scalar->GetPointData()->GetScalars();
  if (!values || values->GetNumberOfComponents() != 1)
  {
    throw UsageError(command + ": '" + path + "': no 1-component point scalars (the anatomy)");
  }
  return scalar;
}

void ParseImageSize(
  const ParsedOptions& options, const std::string& command, int fallback, int size[2])
{
  size[0] = size[1] = fallback;
  if (!options.Has("--size"))
  {
    return;
  }
  const std::string text = options.Get("--size");
  const size_t comma = text.find(',');
  char* end = nullptr;
  const long width = std::strtol(text.c_str(), &end, 10);
  const bool widthOk = comma != std::string::npos && end == text.c_str() + comma;
  const long height = widthOk ? std::strtol(text.c_str() + comma + 1, &end, 10) : 0;
  if (!widthOk || *end != '\0' || width < 16 || height < 16 || width > 8192 || height > 8192)
  {
    throw UsageError(command + ": option --size needs W,H between 16 and 8192, not '" + text + "'");
  }
  size[0] = static_cast<int>(width);
  size[1] = static_cast<int>(height);
}
}
