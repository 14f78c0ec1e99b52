// Paper fig. 6, stripes along u's projection (fig. 6b): they circle the saddle's
// axis, the rotation that growth alone does not show.
#include "DeformCastFig6Scene.h"

int TestStripesFig6Stripes(int argc, char* argv[])
{
  return RenderFig6(argc, argv, vtkDeformationVolumeProperty::STRIPE_COLOR);
}
