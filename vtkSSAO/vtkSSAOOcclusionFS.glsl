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
//=========================================================================

// Compile-time switches (sample count), substituted by vtkSSAORenderPass.
//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

uniform sampler2D depthTex;
uniform sampler2D normalTex;
uniform sampler2D noiseTex;

// Kernel offsets k_i in tangent space, |k_i| <= 1, generated on the CPU.
uniform vec3 kernel[SSAO_KERNEL_SIZE];

uniform mat4 projMatrix;    // view -> clip, OpenGL convention (column-major)
uniform mat4 invProjMatrix; // clip -> view
uniform vec4 viewZNumerator;   // view z = dot(N, q) / dot(D, q), q = (x, y, depth, 1)
uniform vec4 viewZDenominator;
uniform ivec2 size;         // G-buffer size in pixels
uniform float radius;       // R, view (= world) units
uniform float bias;         // view units
uniform float intensity;    // exponent of the factor

// View-space position of the texel centre at integer pixel p with depth-buffer value d,
// inverting the projection: works for perspective and parallel projections alike.
vec3 ssaoViewPosition(vec2 pixel, float d)
{
  vec4 ndc = vec4(2.0 * pixel / vec2(size) - 1.0, 2.0 * d - 1.0, 1.0);
  vec4 p = invProjMatrix * ndc;
  return p.xyz / p.w;
}

// View-space z of the point at pixel coordinates (x, y) with depth-buffer value d:
// the z and w rows of the inverse projection, rewritten on the CPU in terms of (x, y, d, 1).
float ssaoViewZ(vec2 pixel, float d)
{
  vec4 q = vec4(pixel, d, 1.0);
  return dot(viewZNumerator, q) / dot(viewZDenominator, q);
}

// Direction from P towards the eye.
vec3 ssaoViewDirection(vec3 p)
{
  // projMatrix[3][3] is 1 for a parallel projection and 0 for a perspective one
  return projMatrix[3][3] > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(-p);
}

// Normal from the depth buffer, for pixels whose mapper did not provide one: the cross
// product of the smaller of the forward/backward position differences on each axis, which
// avoids differencing across a depth discontinuity.
vec3 ssaoNormalFromDepth(ivec2 pix, vec3 p)
{
  ivec2 maxPix = size - ivec2(1);
  vec3 px = ssaoViewPosition(vec2(min(pix + ivec2(1, 0), maxPix)) + 0.5,
    texelFetch(depthTex, min(pix + ivec2(1, 0), maxPix), 0).r);
  vec3 mx = ssaoViewPosition(vec2(max(pix - ivec2(1, 0), ivec2(0))) + 0.5,
    texelFetch(depthTex, max(pix - ivec2(1, 0), ivec2(0)), 0).r);
  vec3 py = ssaoViewPosition(vec2(min(pix + ivec2(0, 1), maxPix)) + 0.5,
    texelFetch(depthTex, min(pix + ivec2(0, 1), maxPix), 0).r);
  vec3 my = ssaoViewPosition(vec2(max(pix - ivec2(0, 1), ivec2(0))) + 0.5,
    texelFetch(depthTex, max(pix - ivec2(0, 1), ivec2(0)), 0).r);
  vec3 dx = abs(px.z - p.z) < abs(p.z - mx.z) ? px - p : p - mx;
  vec3 dy = abs(py.z - p.z) < abs(p.z - my.z) ? py - p : p - my;
  vec3 n = cross(dx, dy);
  float len = length(n);
  if (!(len > 0.0))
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
  // background: nothing to occlude, no sample taken; -1 keeps it out of the blur
  if (d >= 1.0)
  {
    gl_FragData[0] = vec4(-1.0);
    return;
  }

  vec3 p = ssaoViewPosition(vec2(pix) + 0.5, d);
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
    ivec2 sp = clamp(ivec2(spix), ivec2(0), maxPix);
    float sd = texelFetch(depthTex, sp, 0).r;
    float sceneZ = ssaoViewZ(vec2(sp) + 0.5, sd);
    float range = smoothstep(0.0, 1.0, radius / abs(p.z - sceneZ));
    // background pixels (depth 1) lie on the far plane, behind every sample: never occluding
    occlusion += valid && sceneZ >= sampleZ + bias ? range : 0.0;
  }

  float ao = clamp(1.0 - occlusion / float(SSAO_KERNEL_SIZE), 0.0, 1.0);
  gl_FragData[0] = vec4(pow(ao, intensity), 0.0, 0.0, 1.0);
}
