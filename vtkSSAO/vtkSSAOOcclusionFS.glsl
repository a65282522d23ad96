//VTK::System::Dec
//=========================================================================
// vtkSSAO: occlusion pass, normal-oriented hemisphere kernel.
// J. Chapman, "SSAO Tutorial" (2011), after M. Mittring, "Finding next gen: CryEngine 2",
// SIGGRAPH 2007. For a shaded point P with normal n and radius R, the occlusion is
//   O(P) = 1/N * sum_i  [z_scene(s_i) >= z(s_i) + bias] * range(P, s_i),
//   s_i  = P + R * TBN * k_i,                          (kernel sample in tangent space)
//   range = smoothstep(0, 1, R / |z(P) - z_scene(s_i)|) (no occlusion from far behind),
// and the output factor is AO = (1 - O)^intensity. View space is VTK's: camera at the
// origin (perspective) looking down -z, so a larger z is closer to the camera.
//
// z_scene(s) is the z stored at the centre of the texel s falls in, up to half a texel away
// from s's own position. At grazing angles the surface's z changes a lot within a texel, and
// the difference would make a plane occlude itself. So z_scene is pushed back by the change
// of P's tangent plane over half a texel (a slope-scaled bias, exact for planes): in 1/z,
// which is affine in screen space for a perspective projection, and in z for a parallel one.
//=========================================================================

// Compile-time switches (sample count), substituted by vtkSSAORenderPass.
//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

uniform sampler2D depthTex;
uniform sampler2D viewZTex;  // linear view z of the G-buffer, ssaoFarViewZ on background
uniform sampler2D normalTex;
uniform sampler2D noiseTex;

// Kernel offsets k_i in tangent space, |k_i| <= 1, generated on the CPU.
uniform vec3 kernel[SSAO_KERNEL_SIZE];

uniform mat4 projMatrix;    // view -> clip, OpenGL convention (column-major)
uniform ivec2 size;         // G-buffer size in pixels
uniform float radius;       // R, view (= world) units
uniform float bias;         // view units
uniform float intensity;    // exponent of the factor

// Scene view z at integer pixel p.
float ssaoSceneZ(ivec2 p)
{
  return texelFetch(viewZTex, p, 0).r;
}

// View-space position of the point with view z at pixel coordinates `pixel`, inverting the
// projection's x and y rows for the known z: clip.x = P00 x + P02 z + P03 and
// clip.w = P32 z + P33, so x = (ndc.x clip.w - P02 z - P03) / P00 (y alike). Perspective and
// parallel projections alike (P32 = -1, P33 = 0, or P32 = 0, P33 = 1), off-axis too.
vec3 ssaoViewPosition(vec2 pixel, float z)
{
  vec2 ndc = 2.0 * pixel / vec2(size) - 1.0;
  float w = projMatrix[2][3] * z + projMatrix[3][3];
  vec2 xy = (ndc * w - vec2(projMatrix[2][0], projMatrix[2][1]) * z -
              vec2(projMatrix[3][0], projMatrix[3][1])) / vec2(projMatrix[0][0], projMatrix[1][1]);
  return vec3(xy, z);
}

// Half-texel change of P's tangent plane (normal n) in screen space (the slope-scaled bias
// described at the top). With K = |n.x| / (W P00) + |n.y| / (H P11): K / |n . p| in -1/z for
// a perspective projection (there z = n.p / (n.x a + n.y b + n.z), a and b affine in the
// pixel), and K / |D| in z for a parallel one, D = n.z - n.x P02 / P00 - n.y P12 / P11.
// Infinite when the plane is seen edge-on: nothing behind its pixels is then known.
float ssaoHalfTexelSlope(vec3 n, vec3 p)
{
  float k = abs(n.x) / (float(size.x) * projMatrix[0][0]) +
    abs(n.y) / (float(size.y) * projMatrix[1][1]);
  float d = projMatrix[3][3] > 0.5
    ? n.z - n.x * projMatrix[2][0] / projMatrix[0][0] - n.y * projMatrix[2][1] / projMatrix[1][1]
    : dot(n, p);
  return k / max(abs(d), 1e-30);
}

// The push-back of a scene z by the half-texel slope s, as the linear-fractional map
// z' = (z - push.y) / (1 + push.x z): perspective, -1/z' = -1/z - s gives push = (s, 0), and
// 1 + s z <= 0 means "pushed beyond infinity"; parallel, z' = z - s gives push = (0, s).
// Kept as a fraction so that the loop compares without dividing.
vec2 ssaoPushBack(float slope)
{
  return projMatrix[3][3] > 0.5 ? vec2(0.0, slope) : vec2(slope, 0.0);
}

// Direction from P towards the eye.
vec3 ssaoViewDirection(vec3 p)
{
  // projMatrix[3][3] is 1 for a parallel projection and 0 for a perspective one
  return projMatrix[3][3] > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(-p);
}

// Position difference along one axis at P (pixel pix): towards the forward or the backward
// neighbour, whichever is closer in depth (not across a depth discontinuity); a background
// neighbour is never used, and with both background the difference is zero.
vec3 ssaoDifference(ivec2 forward, ivec2 backward, vec3 p)
{
  float zf = ssaoSceneZ(forward);
  float zb = ssaoSceneZ(backward);
  vec3 df = ssaoViewPosition(vec2(forward) + 0.5, zf) - p;
  vec3 db = p - ssaoViewPosition(vec2(backward) + 0.5, zb);
  if (ssaoIsFar(zf))
  {
    return ssaoIsFar(zb) ? vec3(0.0) : db;
  }
  return ssaoIsFar(zb) || abs(df.z) < abs(db.z) ? df : db;
}

// Normal from the G-buffer's positions, for pixels whose mapper did not provide one: the
// cross product of the position differences along x and y.
vec3 ssaoNormalFromDepth(ivec2 pix, vec3 p)
{
  ivec2 maxPix = size - ivec2(1);
  vec3 dx = ssaoDifference(min(pix + ivec2(1, 0), maxPix), max(pix - ivec2(1, 0), ivec2(0)), p);
  vec3 dy = ssaoDifference(min(pix + ivec2(0, 1), maxPix), max(pix - ivec2(0, 1), ivec2(0)), p);
  vec3 n = cross(dx, dy);
  float len = length(n);
  if (!(len > 0.0) || len > 1e30)
  {
    return ssaoViewDirection(p);
  }
  n /= len;
  return dot(n, ssaoViewDirection(p)) < 0.0 ? -n : n;
}

void main()
{
  // pixel of the G-buffer under this fragment (texCoord is at the pixel centre)
  ivec2 pix = ivec2(texCoord * vec2(size));
  float d = texelFetch(depthTex, pix, 0).r;
  float z = ssaoSceneZ(pix);
  // background: nothing to occlude, no sample taken; -1 keeps it out of the blur (so are
  // pixels without a view z, which the resolve pass did not get to)
  if (d >= 1.0 || ssaoIsFar(z))
  {
    gl_FragData[0] = vec4(-1.0);
    return;
  }

  vec3 p = ssaoViewPosition(vec2(pix) + 0.5, z);
  vec2 enc = texelFetch(normalTex, pix, 0).rg;
  // (an if, not a ?: select, so that the depth-derived normal costs only where it is used)
  vec3 n;
  if (ssaoHasNormal(enc))
  {
    n = ssaoDecodeNormal(enc);
  }
  else
  {
    n = ssaoNormalFromDepth(pix, p);
  }

  // Per-pixel rotation about the normal from the 4x4 tiled noise texture, and the
  // Gram-Schmidt tangent frame (T, B, n). The rotation vector lies in the view xy plane; when
  // the normal is (nearly) parallel to it, the perpendicular in-plane vector is used instead.
  vec3 rvec = vec3(texelFetch(noiseTex, pix & (SSAO_NOISE_SIZE - 1), 0).rg, 0.0);
  vec3 t = rvec - n * dot(rvec, n);
  if (dot(t, t) < 1e-6)
  {
    rvec = vec3(-rvec.y, rvec.x, 0.0);
    t = rvec - n * dot(rvec, n);
  }
  t = normalize(t);
  vec3 b = cross(n, t);
  mat3 tbn = mat3(t, b, n);

  // The kernel enters linearly: with K = R * TBN the sample is s = p + K k, and its clip
  // coordinates are P (p, 1) + P3 K k, P3 being the first three columns of P. Both 3x3
  // products are formed once per pixel, leaving four dot products per sample.
  mat3 tangentToView = radius * tbn;
  mat3x4 tangentToClip = mat3x4(projMatrix[0], projMatrix[1], projMatrix[2]) * tangentToView;
  vec4 clipP = projMatrix * vec4(p, 1.0);
  vec3 tangentToViewZ = vec3(tangentToView[0].z, tangentToView[1].z, tangentToView[2].z);
  vec2 halfSize = 0.5 * vec2(size);
  vec2 push = ssaoPushBack(ssaoHalfTexelSlope(n, p));

  // Branch-free loop body (SIMD-friendly): a sample counts only when it projects in front of
  // the eye and inside the G-buffer.
  ivec2 maxPix = size - ivec2(1);
  float occlusion = 0.0;
  for (int i = 0; i < SSAO_KERNEL_SIZE; ++i)
  {
    vec4 clip = clipP + tangentToClip * kernel[i];
    float sampleZ = p.z + dot(tangentToViewZ, kernel[i]);
    vec2 spix = clip.xy / clip.w * halfSize + halfSize;
    bool valid = clip.w > 0.0 && all(greaterThanEqual(spix, vec2(0.0))) &&
      all(lessThan(spix, vec2(size)));
    float sceneZ = ssaoSceneZ(clamp(ivec2(spix), ivec2(0), maxPix));
    // pushed-back scene z z' = num / den (den > 0); occluding when z' >= sampleZ + bias, with
    // range R / |z(P) - z'| (background: z = ssaoFarViewZ, never occluding)
    float den = 1.0 + push.x * sceneZ;
    float num = sceneZ - push.y;
    float range = smoothstep(0.0, 1.0, radius * den / abs(p.z * den - num));
    occlusion += valid && den > 0.0 && num >= (sampleZ + bias) * den ? range : 0.0;
  }

  float ao = clamp(1.0 - occlusion / float(SSAO_KERNEL_SIZE), 0.0, 1.0);
  gl_FragData[0] = vec4(pow(ao, intensity), 0.0, 0.0, 1.0);
}
