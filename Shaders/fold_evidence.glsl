//! DeformCast: fold evidence past early ray termination. VTK ends a ray
//! once its opacity passes g_opacityThreshold, which would hide a fold
//! behind a nearly opaque shell, against "folds are never hidden". Here a
//! saturated ray is held instead: its colour is set aside, VTK sees an
//! empty ray and goes on, and each further step only gathers fold opacity
//! (the colour's remaining share, below VTK's own 1/255, is dropped as VTK
//! drops it). The ray ends as VTK's would once the folds' own opacity
//! saturates, after which they cannot change the pixel. Where no block of
//! the field may fold (vtkDeformationSkipGrid) the mapper compiles none of
//! this (vtkDeformationShaderVariant::WithoutFoldFlag): VTK's early
//! termination stands there, and with it its savings.
//! requires: fold_flag.glsl ray_to_field.glsl field_texture.glsl

vec4 focusColor(vec3 fieldTexture, out float measure);

bool g_dvHolding;
vec4 g_dvHeldColor;

void initializeFoldEvidence()
{
  g_dvHolding = false;
  g_dvHeldColor = vec4(0.0);
}

bool holdingSaturatedRay()
{
  return g_dvHolding;
}

// Before VTK's termination test, every step.
void holdSaturatedRay()
{
  if (g_dvHolding && g_dvFoldOpacity > g_opacityThreshold)
  {
    g_fragColor = g_dvHeldColor;
    g_dvHolding = false;
  }
  else if (!g_dvHolding && g_fragColor.a > g_opacityThreshold &&
    !(g_dvFoldOpacity > g_opacityThreshold))
  {
    g_dvHeldColor = g_fragColor;
    g_fragColor = vec4(0.0);
    g_dvHolding = true;
  }
}

// While held, a step samples the focus for its folds alone (foldAware
// gathers them) and nothing is composited, VTK's sample included.
bool gatherFoldEvidenceOnly()
{
  if (!g_dvHolding || g_skip)
  {
    return g_dvHolding;
  }
  g_skip = true;
  vec3 fieldTexture = fieldTextureCoordinate(g_dataPos);
  if (insideField(fieldTexture))
  {
    float measure;
    focusColor(fieldTexture, measure);
  }
  return true;
}

void releaseHeldRay()
{
  if (g_dvHolding)
  {
    g_fragColor = g_dvHeldColor;
    g_dvHolding = false;
  }
}
