#include "vtkDeformationRaycasterInterface.h"

#include <cctype>

namespace
{
const std::string EyePositionUniform = "in_eyePosObjs";
const std::string EyePositionGlobal = "g_eyePosObj";

bool IsIdentifier(char c)
{
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// The text around each whole-identifier occurrence of @a name: up to 16
// characters before it and 2 after it, the spaces next to it skipped.
struct Occurrence
{
  std::string Before;
  std::string After;
};

std::vector<Occurrence> Occurrences(const std::string& shader, const std::string& name)
{
  std::vector<Occurrence> found;
  for (size_t at = shader.find(name); at != std::string::npos; at = shader.find(name, at + 1))
  {
    const size_t end = at + name.size();
    if ((at > 0 && IsIdentifier(shader[at - 1])) ||
      (end < shader.size() && IsIdentifier(shader[end])))
    {
      continue;
    }
    size_t before = at;
    while (before > 0 && std::isspace(static_cast<unsigned char>(shader[before - 1])))
    {
      --before;
    }
    size_t after = end;
    while (after < shader.size() && std::isspace(static_cast<unsigned char>(shader[after])))
    {
      ++after;
    }
    found.push_back({ shader.substr(before >= 16 ? before - 16 : 0, before >= 16 ? 16 : before),
      shader.substr(after, 2) });
  }
  return found;
}

bool EndsWith(const std::string& text, const std::string& end)
{
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}
}

const std::vector<vtkDeformationRaycasterInterface::Tag>&
vtkDeformationRaycasterInterface::GetTags()
{
  static const std::vector<Tag> tags = {
    { "//VTK::DepthPeeling::Dec", "its declarations, after all of VTK's" },
    { "//VTK::Shading::Init", "each ray's set-up: the ray-to-field map, folds, skipping" },
    { "//VTK::Shading::Impl", "each step's sample: the focus, or focus and contours by interest" },
    { "//VTK::Terminate::Impl", "the hold of a saturated ray, before VTK's early termination" },
    { "//VTK::Shading::Exit", "the folds over each ray's colour, after the loop" },
  };
  return tags;
}

const std::vector<std::string>& vtkDeformationRaycasterInterface::GetNames()
{
  static const std::vector<std::string> names = { "g_dataPos", "g_dirStep", "g_currentT",
    "g_terminatePointMax", "g_fragColor", "g_skip", "g_opacityThreshold", "in_volume",
    "in_volume_scale", "in_volume_bias", "in_sampleDistance", "ip_inverseTextureDataAdjusted",
    "computeRayDirection" };
  return names;
}

std::vector<vtkDeformationRaycasterInterface::Tag> vtkDeformationRaycasterInterface::MissingTags(
  const std::string& fragmentTemplate)
{
  std::vector<Tag> missing;
  for (const Tag& tag : GetTags())
  {
    if (fragmentTemplate.find(tag.Name) == std::string::npos)
    {
      missing.push_back(tag);
    }
  }
  return missing;
}

std::vector<std::string> vtkDeformationRaycasterInterface::MissingNames(
  const std::string& finishedShader)
{
  std::vector<std::string> missing;
  for (const std::string& name : GetNames())
  {
    if (Occurrences(finishedShader, name).empty())
    {
      missing.push_back(name);
    }
  }
  return missing;
}

std::string vtkDeformationRaycasterInterface::EyePosition(const std::string& finishedShader)
{
  for (const Occurrence& use : Occurrences(finishedShader, EyePositionUniform))
  {
    if (EndsWith(use.Before, "uniform vec3") && use.After.compare(0, 1, "[") == 0)
    {
      return EyePositionUniform + "[0]";
    }
  }
  // VTK 9.3.1 and later still declare the global: only an assignment counts.
  for (const Occurrence& use : Occurrences(finishedShader, EyePositionGlobal))
  {
    if (use.After.compare(0, 1, "=") == 0 && use.After != "==")
    {
      return EyePositionGlobal + ".xyz";
    }
  }
  return std::string();
}

bool vtkDeformationRaycasterInterface::Complete(std::string& finishedShader, std::string* error)
{
  const std::string eye = EyePosition(finishedShader);
  if (eye.empty())
  {
    if (error)
    {
      *error = "VTK's ray-cast shader holds no eye position (neither the uniform " +
        EyePositionUniform + " nor an assignment to " + EyePositionGlobal +
        "): DeformCast does not know this VTK release";
    }
    return false;
  }
  finishedShader += "\nvec3 eyePositionInDataset()\n{\n  return " + eye + ";\n}\n";
  return true;
}
