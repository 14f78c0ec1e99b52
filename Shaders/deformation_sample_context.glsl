//! DeformCast: one ray step in context (paper 3.3): the focus at the ray
//! position and the static context (contours) at the morphed position
//! p + t u(p), and the dynamic context (the overlay's deformed contours)
//! where it is compiled in; the mode of highest weighted interest supplies
//! the colour and opacity of the step.
//! requires: ray_to_field.glsl field_texture.glsl front_to_back.glsl static_context.glsl interest.glsl

// Interest thresholds (a, b) of each mode's domain value: |g| (or |u| for
// the magnitude focus) for focus, contourness for static context.
uniform vec2 dc_focusInterest;
uniform vec2 dc_staticContextInterest;
uniform float dc_focusWeight;
uniform float dc_staticContextWeight;
uniform vec3 dc_contourColor;
// The morph's t: 0 the scalar as it is, 1 moved by the whole field, beyond
// [0, 1] a caricature. Outside the field the context does not move.
uniform float dc_morph;

vec4 focusColor(vec3 fieldTexture, out float measure);
vec4 focusSurfaceColor(vec4 color, vec3 fieldTexture, vec3 physical);
vec4 lit(vec4 color, vec3 gradient, vec3 physical);
float dynamicContext(vec3 physical, vec3 displacement, out vec4 color);

void compositeDeformationSample()
{
  if (g_skip)
  {
    return;
  }
  vec3 physical = physicalPosition(g_dataPos);
  vec3 fieldTexture = fieldTextureCoordinate(g_dataPos);
  vec4 focus = vec4(0.0);
  float focusInterest = 0.0;
  vec3 displacement = vec3(0.0);
  if (insideField(fieldTexture))
  {
    float measure;
    focus = focusColor(fieldTexture, measure);
    focusInterest = dc_focusWeight * interest(measure, dc_focusInterest);
    displacement = sampleDisplacement(fieldTexture);
  }
  vec3 contextGradient;
  float c = contournessAt(physical + dc_morph * displacement, physical, contextGradient);
  float staticInterest = dc_staticContextWeight * interest(c, dc_staticContextInterest);
  vec4 dynamic;
  float dynamicInterest = dynamicContext(physical, displacement, dynamic);
  int mode = strongestMode(staticInterest, focusInterest, dynamicInterest);
  // One composite of the chosen colour: a software rasteriser runs every
  // branch, and each composite's opacity correction costs a pow.
  vec4 chosen = vec4(0.0);
  if (mode == FocusMode)
  {
    chosen = focusSurfaceColor(focus, fieldTexture, physical);
  }
  else if (mode == StaticContextMode)
  {
    chosen = lit(contourColor(c, dc_contourColor), contextGradient, physical);
  }
  else if (mode == DynamicContextMode)
  {
    chosen = dynamic;
  }
  compositeFrontToBack(chosen);
}
