//! DeformCast: empty-space skipping disabled (no uniform, no cost).

void initializeSkipping()
{
}

bool skipEmptySpace(bool foldsOnly)
{
  return false;
}
