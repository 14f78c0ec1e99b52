// Paper fig. 6, the stripes coloured by |u| (fig. 6d): blue small, orange large.
#include "DeformCastFig6Scene.h"

int TestStripesFig6Magnitude(int argc, char* argv[])
{
  return RenderFig6(argc, argv, vtkDeformationVolumeProperty::STRIPE_MAGNITUDE);
}
