// Paper fig. 6's sequence on the fig6 preset (a saddle with an exact
// rotation about its axis, 128^3): the same growth features without texture,
// with stripes along u, and with the stripes coloured by the angle between u
// and the surface or by |u|, blue (low) to orange (high).
#ifndef DeformCastFig6Scene_h
#define DeformCastFig6Scene_h

#include "DeformCastTestScene.h"

#include <vtkPiecewiseFunction.h>
#include <vtkRegressionTestImage.h>

/// Render fig. 6 with stripes (or none, @a coloring < 0) and compare it with
/// the test's baseline.
inline int RenderFig6(int argc, char* argv[], int coloring)
{
  DeformCastTestScene scene("fig6", 240);
  vtkDeformationVolumeProperty* property = scene.Property();
  // Nearly opaque a voxel into a feature: a thin shell, so that the rays
  // composite the stripes of one depth, not a blur of many.
  property->SetGrowthOpacity(vtkDeformationVolumeProperty::OpacityRamp(0.1, 0.15, 1.0, 1.0));
  property->SetStripes(coloring >= 0);
  if (coloring >= 0)
  {
    property->SetStripeColoring(coloring);
    property->SetStripeWidth(4.0);
  }
  scene.ResetCamera();
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkRegressionTester::FAILED ? 1 : 0;
}

#endif
