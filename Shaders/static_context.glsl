//! DeformCast: static context (paper 3.2, fig. 3b): thin dark silhouettes
//! where the scalar's boundary surfaces are seen edge-on, with opacity from
//! contourness through their own transfer function.
//! requires: scalar_texture.glsl contourness.glsl transfer_table.glsl view_direction.glsl
//! (and scalar_gradient.glsl or scalar_gradient_texture.glsl: scalarAndGradient)

uniform float dc_contourSharpness;
uniform sampler2D dc_contourOpacityTable;
uniform vec2 dc_contourOpacityDomain;

vec4 scalarAndGradient(vec3 scalarTexture);

// Contourness of the scalar at @a contextPosition, seen from the sample at
// @a physical (they differ where the morph moves the context), and the
// scalar's gradient there, the contours' normal for lighting.
float contournessAt(vec3 contextPosition, vec3 physical, out vec3 gradient)
{
  gradient = vec3(0.0);
  vec3 scalarTexture = scalarTextureCoordinate(contextPosition);
  if (!insideScalar(scalarTexture))
  {
    return 0.0;
  }
  vec4 scalar = scalarAndGradient(scalarTexture);
  gradient = scalar.yzw;
  return contourness(scalar.x, gradient, towardsCamera(physical), dc_contourSharpness);
}

// Opacity per unit length of contours with contourness @a c, in colour @a color.
vec4 contourColor(float c, vec3 color)
{
  return vec4(color, lookUpOpacity(dc_contourOpacityTable, dc_contourOpacityDomain, c));
}
