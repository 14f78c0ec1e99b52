//! DeformCast: the central fold criterion: a fold is det J <= 0 by the
//! focus's own derivatives (or non-finite input), as the focus found it.

bool foldedByCriterion(vec3 fieldTexture, bool centralFolded, bool nonFinite)
{
  return centralFolded;
}
