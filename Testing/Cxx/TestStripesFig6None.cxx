// Paper fig. 6, no texture: the features alone (fig. 6a).
#include "DeformCastFig6Scene.h"

int TestStripesFig6None(int argc, char* argv[])
{
  return RenderFig6(argc, argv, -1);
}
