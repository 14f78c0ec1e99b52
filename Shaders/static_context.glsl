//! DeformCast: static context (paper 3.2, fig. 3b): thin dark silhouettes
//! where the scalar's boundary surfaces are seen edge-on, with opacity from
//! contourness through their own transfer function.
//! requires: scalar_texture.glsl scalar_gradient.glsl contourness.glsl transfer_table.glsl

uniform float dc_contourSharpness;
uniform sampler2D dc_contourOpacityTable;
uniform vec2 dc_contourOpacityDomain;
uniform int dc_parallelProjection;

// e per sample, so that a perspective camera sees each silhouette along its
// own line of sight; VTK's eye position is in the volume's dataset frame.
vec3 towardsCamera(vec3 physical)
{
  return dc_parallelProjection != 0 ? -computeRayDirection()
                                    : directionTowardsCamera(physical, g_eyePosObj.xyz);
}

// Contourness of the scalar at @a contextPosition, seen from the sample at
// @a physical (they differ where the morph moves the context).
float contournessAt(vec3 contextPosition, vec3 physical)
{
  vec3 scalarTexture = scalarTextureCoordinate(contextPosition);
  if (!insideScalar(scalarTexture))
  {
    return 0.0;
  }
  return contourness(sampleScalar(scalarTexture), scalarGradient(scalarTexture),
    towardsCamera(physical), dc_contourSharpness);
}

// Opacity per unit length of contours with contourness @a c, in colour @a color.
vec4 contourColor(float c, vec3 color)
{
  return vec4(color, lookUpOpacity(dc_contourOpacityTable, dc_contourOpacityDomain, c));
}
