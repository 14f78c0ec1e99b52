// Runs the GLSL harness (Testing/GLSL) on a field: the Shaders/
// growth functions at every voxel centre, as the ray caster calls them.
#ifndef DeformCastGlslHarness_h
#define DeformCastGlslHarness_h

#include "vtkDeformationMeasures.h"
#include "vtkDeformationShaderLibrary.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

inline std::string DeformCastQuoted(const std::string& text)
{
  return "'" + text + "'";
}

/**
 * Growth, det J - 1, the fold flag and |u| (four floats per voxel) of
 * @a field's float vectors by central differences at @a scale, computed by
 * the harness; files in @a work are named after @a tag, so tests running at
 * once do not share them.
 */
inline bool RunGlslHarness(const std::string& harness, const std::string& kernel,
  const std::string& work, const std::string& tag, vtkImageData* field, double scale,
  std::vector<float>& results)
{
  const std::string shaderPath = work + "/" + tag + ".glsl";
  const std::string fieldPath = work + "/" + tag + "-field.raw";
  const std::string outputPath = work + "/" + tag + "-growth.raw";
  std::string error;
  std::ofstream(shaderPath) << vtkDeformationShaderLibrary::Compose(
    { "growth_central_differences.glsl" }, &error);
  auto u = vtkFloatArray::SafeDownCast(field->GetPointData()->GetVectors());
  std::ofstream(fieldPath, std::ios::binary)
    .write(reinterpret_cast<const char*>(u->GetPointer(0)), u->GetDataSize() * sizeof(float));

  vtkNew<vtkMatrix3x3> physicalToIndex;
  physicalToIndex->DeepCopy(field->GetDirectionMatrix());
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      physicalToIndex->SetElement(
        row, column, physicalToIndex->GetElement(row, column) * field->GetSpacing()[column]);
    }
  }
  physicalToIndex->Invert();
  int dimensions[3];
  field->GetDimensions(dimensions);
  std::string command = DeformCastQuoted(harness) + " " + DeformCastQuoted(shaderPath) + " " +
    DeformCastQuoted(kernel) + " " + DeformCastQuoted(fieldPath);
  for (int k = 0; k < 3; ++k)
  {
    command += " " + std::to_string(dimensions[k]);
  }
  command += " " + std::to_string(scale);
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      std::ostringstream number;
      number.precision(17);
      number << physicalToIndex->GetElement(row, column);
      command += " " + number.str();
    }
  }
  command += " " + DeformCastQuoted(outputPath);
  if (std::system(command.c_str()) != 0)
  {
    std::cerr << "harness failed: " << command << "\n";
    return false;
  }
  results.assign(4 * field->GetNumberOfPoints(), 0.0f);
  std::ifstream(outputPath, std::ios::binary)
    .read(reinterpret_cast<char*>(results.data()), results.size() * sizeof(float));
  return true;
}

/// The CPU reference the harness is held to: every measure of @a field by
/// central differences at @a scale, in double precision.
inline vtkSmartPointer<vtkImageData> CpuReferenceMeasures(vtkImageData* field, double scale)
{
  vtkNew<vtkDeformationMeasures> cpu;
  cpu->SetInputData(field);
  cpu->SetScale(scale);
  cpu->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  cpu->Update();
  return cpu->GetOutput();
}

#endif
