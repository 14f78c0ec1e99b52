//! DeformCast: interest functions (paper 3.3): which mode shows at a sample.
//! CPU twin: DeformationMath.h.

const int NoMode = -1;
const int StaticContextMode = 0;
const int FocusMode = 1;
const int DynamicContextMode = 2;

// The double-threshold ramp I = clamp((d - a) / (b - a), 0, 1); a = b (or
// b < a) is a step at a.
float interest(float value, vec2 thresholds)
{
  float width = thresholds.y - thresholds.x;
  return width > 0.0 ? clamp((value - thresholds.x) / width, 0.0, 1.0)
                     : (value >= thresholds.x ? 1.0 : 0.0);
}

// The mode with the highest weighted interest; ties go to static context,
// then focus; nothing of interest anywhere selects no mode.
int strongestMode(float staticContext, float focus, float dynamicContext)
{
  float strongest = max(staticContext, max(focus, dynamicContext));
  if (!(strongest > 0.0))
  {
    return NoMode;
  }
  return staticContext == strongest ? StaticContextMode
                                    : (focus == strongest ? FocusMode : DynamicContextMode);
}
