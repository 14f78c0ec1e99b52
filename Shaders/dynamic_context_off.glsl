//! DeformCast: dynamic context disabled (no uniform, no cost).

float dynamicContext(vec3 physical, vec3 displacement, out vec4 color)
{
  color = vec4(0.0);
  return 0.0;
}
