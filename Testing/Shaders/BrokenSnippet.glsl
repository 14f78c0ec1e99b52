// Deliberately broken: a vec3 assigned to a float.
float brokenOnPurpose(mat3 a)
{
  float wrong = a[0];
  return wrong;
}
