// The morph and overlay tests' scene: a ball (radius 14) seen along -z
// under a broad translation along x (4 voxels, falloff 60), its left rim on
// the line y = z = 32 where the contours are read.
#ifndef DeformCastMorphScene_h
#define DeformCastMorphScene_h

#include "DeformCastTestScene.h"

#include <cmath>

struct DeformCastMorphScene : DeformCastTestScene
{
  DeformCastMorphScene()
    : DeformCastTestScene("fig2", 200)
  {
    this->Source->RemoveAllPrimitives();
    const double centre[3] = { 32.0, 32.0, 32.0 }, along[3] = { 1.0, 0.0, 0.0 };
    this->Source->AddPrimitive(
      vtkSyntheticDeformationSource::TRANSLATION, centre, 4.0, 60.0, along);
    this->Mapper->SetInputData(DeformCastBall(14.0, 0.8));
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(32.0, 32.0, 250.0);
    camera->SetFocalPoint(32.0, 32.0, 32.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(20.0);
    this->Renderer->ResetCameraClippingRange();
  }

  /// Along y = z = 32 left of the centre, to a quarter voxel, the x where @a score of the colour
  /// peaks.
  template <typename Score>
  double Peak(Score score)
  {
    double best = -HUGE_VAL, bestX = 0.0;
    for (double x = 2.0; x < 32.0; x += 0.25)
    {
      const double point[3] = { x, 32.0, 32.0 };
      const double value = score(this->ColorAt(point));
      if (value > best)
      {
        best = value;
        bestX = x;
      }
    }
    return bestX;
  }

  /// The point p on the line where p + t u(p) = @a rim (fixed-point iteration; u is smooth and
  /// small).
  double Morphed(double rim, double t)
  {
    this->Source->Update();
    vtkImageData* field = this->Source->GetOutput();
    double p = rim;
    for (int iteration = 0; iteration < 20; ++iteration)
    {
      p = rim - t * this->DisplacementX(field, p);
    }
    return p;
  }

private:
  /// u_x at (x, 32, 32), linear between grid points (spacing 1).
  static double DisplacementX(vtkImageData* field, double x)
  {
    vtkDataArray* u = field->GetPointData()->GetVectors();
    const int i = static_cast<int>(std::floor(x));
    const double f = x - i;
    int ijk[2][3] = { { i, 32, 32 }, { i + 1, 32, 32 } };
    return (1.0 - f) * u->GetComponent(field->ComputePointId(ijk[0]), 0) +
      f * u->GetComponent(field->ComputePointId(ijk[1]), 0);
  }
};

#endif
