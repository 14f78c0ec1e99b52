//! DeformCast: no fold flag, no fold evidence past early ray termination
//! (no cost): VTK ends saturated rays as it always does.

void initializeFoldEvidence()
{
}

bool holdingSaturatedRay()
{
  return false;
}

void holdSaturatedRay()
{
}

bool gatherFoldEvidenceOnly()
{
  return false;
}

void releaseHeldRay()
{
}
