//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: occlusion pass, normal-oriented hemisphere kernel.
// J. Chapman, "SSAO Tutorial" (2011), after M. Mittring, "Finding next gen: CryEngine 2",
// SIGGRAPH 2007. For a shaded point P with normal n and radius R, the occlusion is
//   O(P) = 1/N * sum_i  [z_scene(s_i) >= z(s_i) + bias] * range(P, s_i),
//   s_i  = P + R * TBN * k_i,                          (kernel sample in tangent space)
//   range = smoothstep(0, 1, R / |z(P) - z_scene(s_i)|) (no occlusion from far behind),
// and the factor is AO = 1 - O (the composite raises it to the power intensity). View space is VTK's: camera at the
// origin (perspective) looking down -z, so a larger z is closer to the camera.
//
// z_scene(s) is the z stored at the centre of the texel s falls in, up to half a texel away
// from s's own position. At grazing angles the surface's z changes a lot within a texel, and
// the difference would make a plane occlude itself. So z_scene is pushed back by the change
// of P's tangent plane over half a texel (a slope-scaled bias, exact for planes): in 1/z,
// which is affine in screen space for a perspective projection, and in z for a parallel one.
//
// Progressive refinement: each still frame rotates the tile's rotations by frameRotation and
// takes the next points of the kernel's Halton sequence (the CPU regenerates the kernel), so
// the running mean (vtkSSAOOutputLib.glsl) averages ever more directions and distances.
//=========================================================================

// Compile-time switches (sample count), substituted by vtkSSAORenderPass.
//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Output

uniform sampler2D noiseTex;

// Kernel offsets k_i in tangent space, |k_i| <= 1, generated on the CPU.
uniform vec3 kernel[SSAO_KERNEL_SIZE];

uniform float radius;       // R, view units (vtkSSAORenderPass's unit for the shaders)
uniform float bias;         // view units
uniform vec2 frameRotation; // (cos, sin) of this frame's extra rotation; (1, 0) unless refining

void main()
{
  ivec2 aoPix;
  ivec2 pix;
  vec3 p;
  vec3 n;
  // background: nothing to occlude, no sample taken; -1 keeps it out of the denoiser
  if (!ssaoFragmentShadingPoint(aoPix, pix, p, n))
  {
    gl_FragData[0] = vec4(-1.0);
    return;
  }

  // Per-pixel rotation about the normal from the 4x4 tiled noise texture, and the
  // Gram-Schmidt tangent frame (T, B, n). The rotation vector lies in the view xy plane; when
  // the normal is (nearly) parallel to it, the perpendicular in-plane vector is used instead.
  vec2 tile = texelFetch(noiseTex, aoPix & (SSAO_NOISE_SIZE - 1), 0).rg;
  vec3 rvec = vec3(tile.x * frameRotation.x - tile.y * frameRotation.y,
    tile.x * frameRotation.y + tile.y * frameRotation.x, 0.0);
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
  ssaoWriteAO(aoPix, ao);
}
