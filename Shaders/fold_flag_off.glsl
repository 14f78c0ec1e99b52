//! DeformCast: fold flag disabled (no uniform, no cost).

void initializeFolds()
{
}

vec4 foldAware(vec4 color, bool folded)
{
  return color;
}

void showFolds()
{
}
