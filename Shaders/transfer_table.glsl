//! DeformCast: a user opacity transfer function as a 1-row table texture.

// Samples at texel centres cover [domain.x, domain.y].
float lookUpOpacity(sampler2D table, vec2 domain, float value)
{
  float width = float(textureSize(table, 0).x);
  float position = clamp((value - domain.x) / (domain.y - domain.x), 0.0, 1.0);
  return texture(table, vec2((position * (width - 1.0) + 0.5) / width, 0.5)).r;
}
