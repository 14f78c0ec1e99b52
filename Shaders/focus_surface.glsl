//! DeformCast: the focus's surfaces textured and lit (paper 3.4, 3.5): the
//! normal is the gradient of the focus's domain value, computed only where
//! the focus shows, since live it costs six more samples of the measure
//! (one fetch shared with the growth's from a measure texture).
//! requires: field_texture.glsl

vec3 focusMeasureGradient(vec3 fieldTexture);
vec3 striped(vec3 color, vec3 gradient, vec3 displacement, vec3 physical);
vec3 limbDarkened(vec3 color, float opacity);
vec4 lit(vec4 color, vec3 gradient, vec3 physical);

vec4 focusSurfaceColor(vec4 color, vec3 fieldTexture, vec3 physical)
{
  if (!(color.a > 0.0))
  {
    return color;
  }
  vec3 gradient = focusMeasureGradient(fieldTexture);
  vec3 textured = striped(color.rgb, gradient, sampleDisplacement(fieldTexture), physical);
  return lit(vec4(limbDarkened(textured, color.a), color.a), gradient, physical);
}
