//! DeformCast: smeared noise, a dynamic context style on the volume (paper
//! 3.2, fig. 3c): a seeded spot noise (vtkDeformationSmearMode) sampled at
//! p + lambda u(p) for dc_smearSamples values of lambda spread evenly over
//! [0, dc_smearLength]; each spot becomes a streak along u of length
//! dc_smearLength |u|, shaded as a line along u (paper 3.4).
//! CPU twin: DeformationMath.h (streamlineDiffuse).
//! requires: static_context.glsl

uniform sampler3D dc_smearNoise;
// Physical coordinates to the noise's (which repeats): its texels are cubes
// of half the field's smallest spacing (vtkDeformationSmearMode).
uniform float dc_smearNoiseScale;
uniform float dc_smearLength;
// A loop bound, not a define: changing the sample count rebuilds no shader.
uniform int dc_smearSamples;
uniform vec3 dc_smearColor;
uniform float dc_smearOpacity;

float smearNoiseAt(vec3 physical)
{
  return texture(dc_smearNoise, physical * dc_smearNoiseScale).r;
}

// The maximum rather than the mean over lambda: the spots are sparse, and
// a mean would dim every streak by the sample count.
float smearValue(vec3 physical, vec3 displacement)
{
  float spacing = dc_smearSamples > 1 ? dc_smearLength / float(dc_smearSamples - 1) : 0.0;
  float smear = 0.0;
  for (int i = 0; i < dc_smearSamples; ++i)
  {
    smear = max(smear, smearNoiseAt(physical + (float(i) * spacing) * displacement));
  }
  return smear;
}

// Banks's line lighting: of the normals perpendicular to the tangent, the
// one closest to the light.
float streamlineDiffuse(vec3 tangent, vec3 towardsLight)
{
  float along = dot(tangent, towardsLight);
  return sqrt(max(1.0 - along * along, 0.0));
}

// The smear's colour and opacity per unit length, lit by a headlight (the
// light of VTK's default renderer) with a fixed ambient part so that streaks
// along the line of sight stay visible.
vec4 smearColor(vec3 physical, vec3 displacement)
{
  float magnitude = length(displacement);
  if (!(magnitude > 0.0))
  {
    return vec4(0.0);
  }
  float smear = smearValue(physical, displacement);
  float diffuse = streamlineDiffuse(displacement / magnitude, towardsCamera(physical));
  return vec4(dc_smearColor * (0.35 + 0.65 * diffuse), dc_smearOpacity * smear);
}
