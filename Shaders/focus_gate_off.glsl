//! DeformCast: the focus evaluated at every sample inside the field.

bool focusMayMatter()
{
  return true;
}
