//! DeformCast: one ray step without context: the focus sample at the ray
//! position, composited before VTK's own sample there.
//! requires: ray_to_field.glsl field_texture.glsl front_to_back.glsl

vec4 focusColor(vec3 fieldTexture, out float measure);
vec4 focusSurfaceColor(vec4 color, vec3 fieldTexture, vec3 physical);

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
  float measure;
  vec4 focus = focusColor(fieldTexture, measure);
  compositeFrontToBack(focusSurfaceColor(focus, fieldTexture, physicalPosition(g_dataPos)));
}
