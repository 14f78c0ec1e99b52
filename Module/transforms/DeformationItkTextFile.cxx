// ITK's text transform files (.tfm, .txt), read as itk::TxtTransformIO
// reads them: "Name: value" lines, '#' comments, a Transform line before
// its Parameters and FixedParameters.
#include "DeformationTransformFiles.h"

#include "DeformationTransformText.h"

#include <fstream>
#include <sstream>

namespace
{
std::string Trim(const std::string& text)
{
  const size_t first = text.find_first_not_of(" \t\r\n");
  const size_t last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}
}

namespace deformcast
{
bool LooksLikeItkTextTransform(const std::string& text)
{
  return text.rfind("#Insight Transform File", 0) == 0;
}

bool ReadItkTextTransformFile(
  const std::string& path, std::vector<ItkTransformRecord>& records, std::string& problem)
{
  std::ifstream file(path, std::ios::binary);
  std::string line;
  int number = 0;
  while (std::getline(file, line))
  {
    ++number;
    line = Trim(line);
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    const size_t colon = line.find(':');
    const std::string where = "line " + std::to_string(number);
    if (colon == std::string::npos)
    {
      problem = where + " is neither a comment nor 'Name: value'";
      return false;
    }
    const std::string name = Trim(line.substr(0, colon));
    const std::string value = Trim(line.substr(colon + 1));
    if (name == "Transform")
    {
      records.push_back({ value, {}, {} });
      continue;
    }
    if (name == "ComponentTransformFile")
    {
      problem =
        where + ": a composite of transform files (ComponentTransformFile) is not supported";
      return false;
    }
    if (name != "Parameters" && name != "FixedParameters")
    {
      problem = where + ": unknown entry '" + name + "'";
      return false;
    }
    if (records.empty())
    {
      problem = where + ": " + name + " before any Transform line";
      return false;
    }
    std::vector<double>& values =
      name == "Parameters" ? records.back().Parameters : records.back().FixedParameters;
    if (!ParseFiniteNumbers(value, values, problem))
    {
      problem = where + ", " + records.back().Type + "'s " + name + ": " + problem;
      return false;
    }
    // A float transform's text holds the shortest decimal of each float:
    // as float it is the value the writer held.
    if (name == "Parameters" && records.back().Type.find("_float_") != std::string::npos)
    {
      for (double& parameter : values)
      {
        parameter = static_cast<float>(parameter);
      }
    }
  }
  if (records.empty())
  {
    problem = "no Transform line: not a transform file ITK wrote";
    return false;
  }
  return true;
}
}
