//! DeformCast: Phong lighting (paper 3.4) by the renderer's first light, on
//! the focus and the contours, with the normal each mode's measure gives.
//! Two-sided: a feature's measure may rise inwards or outwards.
//! requires: view_direction.glsl
//! CPU twin: DeformationMath.h (phong).

// In the volume's dataset frame: a directional light's direction towards
// it, or a positional light's position.
uniform vec3 dc_light;
uniform int dc_lightPositional;
uniform vec3 dc_lightColor;
// Ambient, diffuse, specular, specular power.
uniform vec4 dc_lightingCoefficients;

vec3 phong(vec3 color, vec3 normal, vec3 towardsLight, vec3 towardsViewer, vec4 coefficients,
  vec3 lightColor)
{
  vec3 facing = dot(normal, towardsViewer) < 0.0 ? -normal : normal;
  float diffuse = max(dot(facing, towardsLight), 0.0);
  vec3 halfway = normalize(towardsLight + towardsViewer);
  float specular = diffuse > 0.0 ? pow(max(dot(facing, halfway), 0.0), coefficients.w) : 0.0;
  return color * (coefficients.x + coefficients.y * diffuse * lightColor) +
    coefficients.z * specular * lightColor;
}

vec3 towardsLight(vec3 physical)
{
  return dc_lightPositional != 0 ? normalize(dc_light - physical) : dc_light;
}

// Where the measure has no gradient there is no surface to light: the
// colour stays as it is.
vec4 lit(vec4 color, vec3 gradient, vec3 physical)
{
  float size = length(gradient);
  if (!(size > 0.0) || !(color.a > 0.0))
  {
    return color;
  }
  return vec4(phong(color.rgb, gradient / size, towardsLight(physical), towardsCamera(physical),
                dc_lightingCoefficients, dc_lightColor),
    color.a);
}
