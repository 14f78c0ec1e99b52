// The scenes BenchmarkRendering measures, each a scalar volume, a
// displacement field and a sample distance: the fig. 2 preset (its |u| as
// the scalar, as BenchmarkFocusFrameTime), the knee preset among its
// anatomy, and the Colin27 brain with a synthetic registration-like field
// that is sparse (growth only in three small regions).
#ifndef BenchmarkRenderingScenes_h
#define BenchmarkRenderingScenes_h

#include "vtkDeformationIO.h"
#include "vtkDeformationMeasures.h"
#include "vtkSyntheticDeformationSource.h"
#include "vtkSyntheticKneeSource.h"

#include <vtkImageData.h>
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

#endif
