// Paper fig. 6, the stripes coloured by the angle between u and the surface
// (fig. 6c): blue where u runs along the surface, orange where it crosses it.
#include "DeformCastFig6Scene.h"

int TestStripesFig6Angle(int argc, char* argv[])
{
  return RenderFig6(argc, argv, vtkDeformationVolumeProperty::STRIPE_ANGLE);
}
