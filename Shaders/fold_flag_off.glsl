//! DeformView: fold flag disabled (no uniform, no cost).

vec4 foldAware(vec4 color, bool folded)
{
  return color;
}
