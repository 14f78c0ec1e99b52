#include "vtkDeformationShaderLibrary.h"

#include "DeformationShaderTable.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace
{
const char* FindSource(const std::string& fileName)
{
  for (const ShaderFile& file : ShaderFiles)
  {
    if (fileName == file.Name)
    {
      return file.Source;
    }
  }
  return nullptr;
}

// Depth-first: requirements are appended before the file that needs them.
bool AppendWithRequirements(const std::string& fileName, std::vector<std::string>& ordered,
  std::set<std::string>& inProgress, std::string* error)
{
  if (std::find(ordered.begin(), ordered.end(), fileName) != ordered.end())
  {
    return true;
  }
  if (!FindSource(fileName))
  {
    *error = "unknown shader file '" + fileName + "'";
    return false;
  }
  if (!inProgress.insert(fileName).second)
  {
    *error = "shader requirement cycle through '" + fileName + "'";
    return false;
  }
  for (const std::string& requirement : vtkDeformationShaderLibrary::GetRequirements(fileName))
  {
    if (!AppendWithRequirements(requirement, ordered, inProgress, error))
    {
      return false;
    }
  }
  inProgress.erase(fileName);
  ordered.push_back(fileName);
  return true;
}
}

std::vector<std::string> vtkDeformationShaderLibrary::GetFileNames()
{
  std::vector<std::string> names;
  for (const ShaderFile& file : ShaderFiles)
  {
    names.emplace_back(file.Name);
  }
  return names;
}

std::string vtkDeformationShaderLibrary::GetSource(const std::string& fileName)
{
  const char* source = FindSource(fileName);
  return source ? source : "";
}

std::vector<std::string> vtkDeformationShaderLibrary::GetRequirements(const std::string& fileName)
{
  static const std::string marker = "//! requires:";
  std::vector<std::string> requirements;
  std::istringstream lines(GetSource(fileName));
  for (std::string line; std::getline(lines, line);)
  {
    if (line.compare(0, marker.size(), marker) == 0)
    {
      std::istringstream names(line.substr(marker.size()));
      for (std::string name; names >> name;)
      {
        requirements.push_back(name);
      }
    }
  }
  return requirements;
}

std::string vtkDeformationShaderLibrary::Compose(
  const std::vector<std::string>& fileNames, std::string* error)
{
  std::vector<std::string> ordered;
  std::set<std::string> inProgress;
  std::string ignored;
  std::string* message = error ? error : &ignored;
  for (const std::string& fileName : fileNames)
  {
    if (!AppendWithRequirements(fileName, ordered, inProgress, message))
    {
      return std::string();
    }
  }
  std::string composed;
  for (const std::string& fileName : ordered)
  {
    composed += "// ---- " + fileName + "\n" + GetSource(fileName) + "\n";
  }
  return composed;
}

void vtkDeformationShaderLibrary::SplitDefinitions(
  const std::string& composed, std::string& declarations, std::string& definitions)
{
  declarations.clear();
  definitions.clear();
  std::string header;
  bool inBody = false;
  std::istringstream lines(composed);
  for (std::string line; std::getline(lines, line);)
  {
    if (inBody)
    {
      definitions += line + "\n";
      inBody = line != "}";
    }
    else if (line == "{")
    {
      declarations += header.substr(0, header.size() - 1) + ";\n";
      definitions += header + line + "\n";
      header.clear();
      inBody = true;
    }
    else if (line.empty() || line.compare(0, 2, "//") == 0 || line.back() == ';')
    {
      declarations += header + line + "\n";
      header.clear();
    }
    else
    {
      header += line + "\n";
    }
  }
  declarations += header;
}
