//VTK::System::Dec
//=========================================================================
// vtkSSAO: occlusion pass, horizon-based ground-truth AO (GTAO).
// J. Jimenez, X.-C. Wu, A. Pesce, A. Jarabo, "Practical Realtime Strategies for Accurate
// Indirect Occlusion", SIGGRAPH 2016 course (and Intel's XeGTAO, 2021). The cosine-weighted
// visibility V(P) = 1/pi * integral over the hemisphere of v(w) (n . w) dw is written as an
// integral over slices through the view direction v (angle phi about v) of an inner integral
// over the angle h in the slice:
//   V = 1/pi * integral_0^pi  a(phi) dphi,   a = |n_p| * (arc(h0) + arc(h1)),
//   arc(h) = (cos(gamma) + 2 h sin(gamma) - cos(2 h - gamma)) / 4          (paper, eq. 10)
// where n_p is the normal projected into the slice, gamma its angle to v, and h0 <= 0 <= h1
// the horizon angles on both sides: the highest occluder within the radius R found along the
// slice, clamped to the hemisphere around n (gamma -+ pi/2). The slice integral uses
// SSAO_SLICES directions per pixel and SSAO_STEPS samples on each side, rotated and jittered
// per pixel through the 4x4 noise tile (the blur averages the tile). Only occluders within R
// count (binary visibility within R, as the ray-traced reference), with a short falloff at R.
// Perspective and parallel projections: v is -p normalised or +z, and the slice directions
// are screen directions in both.
//=========================================================================

// Compile-time switches (slices and steps), substituted by vtkSSAORenderPass.
//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

uniform sampler2D noiseTex;
uniform float radius;          // R, view (= world) units
uniform float bias;            // view units: how far occluders must rise above the tangent plane
uniform float intensity;       // exponent of the factor
uniform float maxScreenRadius; // cap of R's projection, pixels: cost bound for close-ups

const float ssaoPi = 3.14159265358979;
const float ssaoHalfPi = 1.57079632679490;

float ssaoAcos(float x)
{
  return acos(clamp(x, -1.0, 1.0));
}

// Cosine of the horizon seen from P towards the sample at pixel coordinates s (texel centre),
// or `low` where the sample is off screen, background, or farther than R. The sample is
// lowered by the bias along n, so that P's own surface (rounding puts its samples a hair
// above or below the tangent plane) does not occlude it.
float ssaoHorizonCos(vec2 s, vec3 p, vec3 n, vec3 v, vec2 push, float low)
{
  if (any(lessThan(s, vec2(0.0))) || any(greaterThanEqual(s, vec2(size))))
  {
    return low;
  }
  // the texel's z, pushed back by half a texel of P's slope (ssaoPushBack), at the sample's
  // exact position
  float z = ssaoSceneZ(ivec2(s));
  float den = 1.0 + push.x * z;
  if (!(den > 0.0))
  {
    return low;
  }
  vec3 delta = ssaoViewPosition(s, (z - push.y) / den) - p - bias * n;
  float dist = length(delta);
  // binary visibility within R, softened over 5 % of R centred on R (so that on average it
  // cuts at R); background is infinitely far
  float weight = clamp((1.025 * radius - dist) / (0.05 * radius), 0.0, 1.0);
  return weight > 0.0 ? mix(low, dot(delta, v) / dist, weight) : low;
}

void main()
{
  ivec2 pix = ivec2(texCoord * vec2(size));
  vec3 p;
  vec3 n;
  if (!ssaoShadingPoint(pix, p, n))
  {
    gl_FragData[0] = vec4(-1.0); // background: no samples, left out of the blur
    return;
  }
  vec3 v = ssaoViewDirection(p);
  vec2 push = ssaoPushBack(ssaoHalfTexelSlope(n, p));

  // R projected at P's depth, in pixels (clip w is -z in perspective, 1 in parallel)
  float w = projMatrix[2][3] * p.z + projMatrix[3][3];
  float screenRadius = min(radius * 0.5 * float(size.x) * projMatrix[0][0] / w, maxScreenRadius);
  if (screenRadius < 1.0)
  {
    gl_FragData[0] = vec4(1.0, 0.0, 0.0, 1.0); // R within one pixel: nothing to find
    return;
  }

  // per-pixel rotation of the slices and jitter of the steps, from the noise tile's angle
  vec2 rot = texelFetch(noiseTex, pix & (SSAO_NOISE_SIZE - 1), 0).rg;
  float u = fract(atan(rot.y, rot.x) / (2.0 * ssaoPi) + 1.0);
  float sliceJitter = u;
  float stepJitter = fract(u * float(SSAO_NOISE_SIZE) + 0.5);

  float visibility = 0.0;
  for (int slice = 0; slice < SSAO_SLICES; ++slice)
  {
    float phi = (float(slice) + sliceJitter) * ssaoPi / float(SSAO_SLICES);
    vec2 dir = vec2(cos(phi), sin(phi)); // screen direction; view x and y point the same way

    // the slice plane holds v and the view direction of dir; n projected into it
    vec3 directionVec = vec3(dir, 0.0);
    vec3 orthoDirectionVec = directionVec - dot(directionVec, v) * v;
    vec3 axisVec = normalize(cross(orthoDirectionVec, v));
    vec3 projectedNormal = n - axisVec * dot(n, axisVec);
    float projectedLength = length(projectedNormal);
    float cosGamma = clamp(dot(projectedNormal, v) / max(projectedLength, 1e-20), 0.0, 1.0);
    float side = dot(orthoDirectionVec, projectedNormal) >= 0.0 ? 1.0 : -1.0;
    float gamma = side * ssaoAcos(cosGamma);

    // horizons start at the tangent plane: gamma + pi/2 on the +dir side, gamma - pi/2 on
    // the other
    float low1 = cos(gamma + ssaoHalfPi);
    float low0 = cos(gamma - ssaoHalfPi);
    float cos1 = low1;
    float cos0 = low0;
    for (int step = 0; step < SSAO_STEPS; ++step)
    {
      // distances from 1 pixel to R, denser near P (squared distribution)
      float t = (float(step) + stepJitter) / float(SSAO_STEPS);
      vec2 offset = dir * (1.0 + t * t * (screenRadius - 1.0));
      vec2 centre = vec2(pix) + 0.5;
      cos1 = max(cos1, ssaoHorizonCos(centre + offset, p, n, v, push, low1));
      cos0 = max(cos0, ssaoHorizonCos(centre - offset, p, n, v, push, low0));
    }
    float h1 = ssaoAcos(cos1);
    float h0 = -ssaoAcos(cos0);
    h1 = gamma + min(h1 - gamma, ssaoHalfPi);
    h0 = gamma + max(h0 - gamma, -ssaoHalfPi);

    // inner integral, eq. 10 of the paper
    float sinGamma = sin(gamma);
    float arc0 = (cosGamma + 2.0 * h0 * sinGamma - cos(2.0 * h0 - gamma)) / 4.0;
    float arc1 = (cosGamma + 2.0 * h1 * sinGamma - cos(2.0 * h1 - gamma)) / 4.0;
    visibility += projectedLength * (arc0 + arc1);
  }

  // Not clamped to 1 here: with few slices a pixel's estimate scatters around the true value
  // (the slice through a tilted normal alone gives up to 1.4 on an open plane), and the blur
  // over the noise tile must average the scatter, not its clipped part. The composite clamps.
  float ao = max(visibility / float(SSAO_SLICES), 0.0);
  gl_FragData[0] = vec4(pow(ao, intensity), 0.0, 0.0, 1.0);
}
