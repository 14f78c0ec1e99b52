//! DeformCast: one ray step: the focus sample at the ray position, composited
//! front to back into VTK's g_fragColor before VTK's own sample there.
//! requires: ray_to_field.glsl field_texture.glsl opacity_correction.glsl

vec4 focusColor(vec3 fieldTexture);

void compositeDeformationSample()
{
  if (g_skip)
  {
    return;
  }
  vec3 fieldTexture = fieldTextureCoordinate(g_dataPos);
  if (!insideField(fieldTexture))
  {
    return;
  }
  vec4 color = focusColor(fieldTexture);
  // Most steps miss every feature: skip the opacity correction's pow there.
  if (color.a > 0.0)
  {
    float opacity = opacityPerStep(color.a);
    g_fragColor += (1.0 - g_fragColor.a) * vec4(color.rgb * opacity, opacity);
  }
}
