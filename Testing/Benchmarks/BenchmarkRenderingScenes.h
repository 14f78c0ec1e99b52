// The scenes BenchmarkRendering measures, each a scalar volume, a
// displacement field and a sample distance: the fig. 2 preset (its |u| as
// the scalar, as BenchmarkFocusFrameTime), the knee preset among its
// anatomy, the Colin27 brain with a synthetic registration-like field
// that is sparse (growth only in three small regions), and the brain
// example's own elastix registration (Examples/brain/brain.sh): its dense
// field, with and without the brain mask, and its B-spline transform drawn
// exactly.
#ifndef BenchmarkRenderingScenes_h
#define BenchmarkRenderingScenes_h

#include "vtkDeformationIO.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationTransformReader.h"
#include "vtkSyntheticDeformationSource.h"
#include "vtkSyntheticKneeSource.h"

#include <vtkAbstractTransform.h>
#include <vtkImageData.h>
#include <vtkImageThreshold.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkTimerLog.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

struct BenchmarkScene
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Scalar;
  vtkSmartPointer<vtkImageData> Field;
  /// Drawn exactly in the ray caster (SetFieldTransform) on Field's grid;
  /// null: the field's own vectors.
  vtkSmartPointer<vtkAbstractTransform> Transform;
  /// VTK's binary mask on the scalar's grid (SetMaskInput); null: none.
  vtkSmartPointer<vtkImageData> Mask;
  /// Physical ray step of every mapper in the scene: half the scalar's
  /// finest spacing, or its mean where that is very anisotropic (the knee).
  double SampleDistance = 0.5;
};

/// The median of @a values (the upper one of an even count).
/// Seconds one finished frame of @a window takes, the GPU's work included.
inline double TimedRender(vtkRenderWindow* window)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  window->Render();
  window->WaitForCompletion();
  timer->StopTimer();
  return timer->GetElapsedTime();
}

inline double Median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

inline BenchmarkScene MakeFig2Scene()
{
  BenchmarkScene scene;
  scene.Name = "fig2";
  vtkNew<vtkSyntheticDeformationSource> source;
  source->ApplyPreset("fig2");
  source->Update();
  scene.Field = source->GetOutput();
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(scene.Field);
  measures->ComputeDeterminantOff();
  measures->ComputeGrowthOff();
  measures->ComputeFoldMaskOff();
  measures->Update();
  scene.Scalar = vtkSmartPointer<vtkImageData>::New();
  scene.Scalar->ShallowCopy(measures->GetOutput());
  scene.Scalar->GetPointData()->SetActiveScalars(vtkDeformationMeasures::MagnitudeArrayName());
  scene.SampleDistance = 0.5;
  return scene;
}

inline BenchmarkScene MakeKneeScene()
{
  BenchmarkScene scene;
  scene.Name = "knee";
  vtkNew<vtkSyntheticKneeSource> knee;
  knee->Update();
  scene.Scalar = knee->GetOutput();
  vtkNew<vtkSyntheticDeformationSource> source;
  source->ApplyPreset("knee");
  source->Update();
  scene.Field = source->GetOutput();
  // 0.3 x 0.3 x 2 mm: a step of 0.15 mm would take 1000 steps per ray.
  scene.SampleDistance = 0.5;
  return scene;
}

/**
 * The brain on its own 181 x 217 x 181 grid (direction and origin from the
 * header), and on the same grid a field as a registration of a follow-up
 * scan might give: a little growth (a ventricle widening), a little
 * shrinkage (atrophy) and a broad, weak translation (a head not quite
 * repositioned). Null scalar when @a path cannot be read.
 */
inline BenchmarkScene MakeBrainScene(const std::string& path)
{
  BenchmarkScene scene;
  scene.Name = "brain";
  std::string error;
  scene.Scalar = vtkDeformationIO::Read(path, error);
  if (!scene.Scalar)
  {
    std::cerr << "brain scene left out: " << error << "\n";
    return scene;
  }
  vtkImageData* brain = scene.Scalar;
  vtkNew<vtkSyntheticDeformationSource> source;
  int dimensions[3];
  brain->GetDimensions(dimensions);
  source->SetDimensions(dimensions);
  source->SetSpacing(brain->GetSpacing());
  source->SetOrigin(brain->GetOrigin());
  double direction[9];
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      direction[3 * row + column] = brain->GetDirectionMatrix()->GetElement(row, column);
    }
  }
  source->SetDirectionMatrix(direction);
  double centre[3];
  brain->TransformContinuousIndexToPhysicalPoint(
    0.5 * (dimensions[0] - 1), 0.55 * (dimensions[1] - 1), 0.55 * (dimensions[2] - 1), centre);
  const double growthCentre[3] = { centre[0] + 8.0, centre[1], centre[2] + 5.0 };
  const double shrinkageCentre[3] = { centre[0] - 35.0, centre[1] + 20.0, centre[2] + 15.0 };
  const double axis[3] = { 0.6, 0.3, 0.74 };
  source->AddPrimitive(vtkSyntheticDeformationSource::SOURCE, growthCentre, 0.12, 6.0, nullptr);
  source->AddPrimitive(vtkSyntheticDeformationSource::SINK, shrinkageCentre, 0.1, 7.0, nullptr);
  source->AddPrimitive(vtkSyntheticDeformationSource::TRANSLATION, centre, 1.5, 60.0, axis);
  source->Update();
  scene.Field = source->GetOutput();
  scene.SampleDistance = 0.5;
  return scene;
}

/// 255 where @a image is nonzero, 0 elsewhere, on its grid: VTK's binary mask.
inline vtkSmartPointer<vtkImageData> BinaryMask(vtkImageData* image)
{
  vtkNew<vtkImageThreshold> nonzero;
  nonzero->SetInputData(image);
  nonzero->ThresholdBetween(0.0, 0.0);
  nonzero->SetInValue(0);
  nonzero->SetOutValue(255);
  nonzero->SetOutputScalarTypeToUnsignedChar();
  nonzero->Update();
  vtkSmartPointer<vtkImageData> mask = nonzero->GetOutput();
  mask->SetDirectionMatrix(image->GetDirectionMatrix());
  return mask;
}

/**
 * The brain example's registration in @a directory (brain.sh --out): the
 * fixed scan as the scalar and, as @a name says, "elastix" its dense field
 * (transformix -def all), "elastix-masked" the same within brain-mask.mha,
 * "elastix-exact" its B-spline transform on the fixed grid. Null scalar,
 * saying why, when a file is missing.
 */
inline BenchmarkScene MakeRegistrationScene(const std::string& name, const std::string& directory)
{
  BenchmarkScene scene;
  scene.Name = name;
  std::string error;
  auto read = [&](const std::string& file)
  {
    vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(directory + "/" + file, error);
    if (!image)
    {
      std::cerr << name << " scene left out (make it with Examples/brain/brain.sh --spacing 2 "
                << "--out " << directory << "): " << error << "\n";
    }
    return image;
  };
  vtkSmartPointer<vtkImageData> scalar = read("fixed.mha");
  if (!scalar)
  {
    return scene;
  }
  const double* spacing = scalar->GetSpacing();
  scene.SampleDistance = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
  if (name == "elastix-exact")
  {
    vtkNew<vtkDeformationTransformReader> reader;
    reader->AddFileName((directory + "/elastix/TransformParameters.0.txt").c_str());
    if (!reader->Update())
    {
      std::cerr << name << " scene left out: " << reader->GetErrorMessage() << "\n";
      return scene;
    }
    scene.Transform = reader->GetTransform();
    scene.Field = vtkSmartPointer<vtkImageData>::New();
    scene.Field->CopyStructure(scalar);
  }
  else
  {
    scene.Field = read("transformix/deformationField.mhd");
  }
  if (name == "elastix-masked")
  {
    vtkSmartPointer<vtkImageData> mask = read("brain-mask.mha");
    scene.Mask = mask ? BinaryMask(mask) : nullptr;
    scene.Field = mask ? scene.Field : nullptr;
  }
  scene.Scalar = scene.Field ? scalar : nullptr;
  return scene;
}

#endif
