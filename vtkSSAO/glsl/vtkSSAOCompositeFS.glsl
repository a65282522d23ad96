//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: composite into the renderer's framebuffer. Finishes the denoiser (vertical half),
// turns the factor into the final one, f = clamp(ao)^intensity, and applies it:
// - SSAO_COMPOSITE_MODE 0: the lit colour times mix(aoColor, 1, f), like VTK's vtkSSAOPass
//   (with aoColor black, colour * f);
// - SSAO_COMPOSITE_MODE 1: only the ambient and diffuse light are occluded, the specular
//   highlights (their own G-buffer target) are added back unchanged:
//   (colour - specular) * mix(aoColor, 1, f) + specular. Ambient occlusion attenuates light
//   arriving from the environment; a highlight is the reflection of one light's direct beam.
// At half resolution (SSAO_SCALE 2) the factor is upsampled from the half-resolution AO
// instead (denoised by the column pass when Blur is on).
// With SSAO_TRACED (ray-traced refinement of a still view) the factor of a pixel the tracer
// holds is the mean of its traced visibility instead (vtkSSAOTraceFS.glsl), the estimator's
// elsewhere.
// SSAO_OUTPUT_MODE 1 shows f in gray instead. Background pixels keep the background colour,
// and the opaque scene's depth is restored, so translucent geometry, volumes and later passes
// depth-test against it.
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Denoise

uniform sampler2D colorTex;
uniform sampler2D aoTex;   // the factor (R), -1 on background: raw at SSAO_SCALE 1; at
                           // SSAO_SCALE 2 denoised by the column pass, raw when Blur is off
uniform int blur;          // 1: finish the denoiser (vertical half), 0: raw factor
uniform float intensity;   // exponent of the factor
uniform vec3 aoColor;      // what fully occluded light turns into (black: none of it)
#if SSAO_COMPOSITE_MODE == 1
uniform sampler2D specularTex;
#endif
#ifdef SSAO_TRACED
uniform sampler2D originTex; // w: 1 where the tracer holds the pixel's surface
uniform sampler2D tracedTex; // sum of the traced frames' visibility (R)
uniform float tracedFrames;
#endif
// 1 when the renderer does not erase, or is a transparent layer: its background pixels keep
// what lies under them
uniform int keepBackground;

// Joint-bilateral upsampling (Kopf, Cohen, Lischinski, Uyttendaele, "Joint Bilateral
// Upsampling", SIGGRAPH 2007) of AO computed at half resolution (SSAO_SCALE 2) to G-buffer
// pixel pix (position p, encoded normal e): AO pixel a holds the occlusion of G-buffer pixel
// 2a, so pix lies on that lattice (its own value), or halfway between two or four of its
// points. Each of those counts with its bilinear weight (equal: they are equidistant from
// pix) times the denoiser's edge-stopping weight (ssaoEdgeWeight: distance from pix's tangent
// plane, agreement of the normals), so that AO does not cross silhouettes or creases. When none agrees (pix is on a thin feature that no lattice
// point hit), the lattice point closest to pix's tangent plane is taken; with only background
// around, pix is left unoccluded.
float ssaoUpsample(ivec2 pix, vec3 p, vec2 e)
{
  bool hasNormal = ssaoHasNormal(e);
  vec3 n = hasNormal ? ssaoDecodeNormal(e) : ssaoViewDirection(p);
  ivec2 base = pix / SSAO_SCALE;
  ivec2 odd = pix - base * SSAO_SCALE; // 0 on the lattice, 1 halfway (SSAO_SCALE 2)
  ivec2 last = ssaoAOSize() - ivec2(1);
  vec2 acc = vec2(0.0);
  float nearest = 1.0;
  float nearestDistance = 3.0e38;
  for (int j = 0; j <= odd.y; ++j)
  {
    for (int i = 0; i <= odd.x; ++i)
    {
      ivec2 a = min(base + ivec2(i, j), last);
      float ao = texelFetch(aoTex, a, 0).r;
      ivec2 g = ssaoGBufferPixel(a);
      float distance = abs(dot(n, ssaoViewPosition(vec2(g) + 0.5, ssaoSceneZ(g)) - p));
      float w = ssaoEdgeWeight(distance, hasNormal, e, texelFetch(normalTex, g, 0).rg);
      // (background: ao < 0, its distance possibly not a number; both selects drop it)
      bool valid = ao >= 0.0;
      acc += valid && w > 0.0 ? vec2(w * ao, w) : vec2(0.0);
      bool closer = valid && distance < nearestDistance;
      nearest = closer ? ao : nearest;
      nearestDistance = closer ? distance : nearestDistance;
    }
  }
  return acc.y > 0.0 ? acc.x / acc.y : nearest;
}

void main()
{
  // the G-buffer matches the viewport texel for texel
  ivec2 pix = ivec2(texCoord * vec2(size));
  float d = texelFetch(depthTex, pix, 0).r;
  vec4 color = texelFetch(colorTex, pix, 0);
  if (d >= 1.0)
  {
    if (keepBackground != 0)
    {
      discard;
    }
    gl_FragData[0] = color;
    gl_FragDepth = d;
    return;
  }
  float ao = 1.0;
#ifdef SSAO_TRACED
  bool traced = texelFetch(originTex, pix, 0).w > 0.5;
  if (traced)
  {
    ao = texelFetch(tracedTex, pix, 0).r / tracedFrames;
  }
  else
#endif
  {
#if SSAO_SCALE == 1
    ao = texelFetch(aoTex, pix, 0).r;
    if (blur != 0 && ao >= 0.0)
    {
      ao = ssaoDenoiseColumn(pix, ao); // the denoiser's vertical half
    }
#else
    ao = ssaoUpsample(pix, ssaoViewPosition(vec2(pix) + 0.5, ssaoSceneZ(pix)),
      texelFetch(normalTex, pix, 0).rg);
#endif
  }
  // the horizon estimator's raw values may exceed 1 (see vtkSSAOHorizonFS.glsl)
  float f = clamp(ao, 0.0, 1.0);
  f = intensity != 1.0 ? pow(f, intensity) : f;
#if SSAO_OUTPUT_MODE == 1
  gl_FragData[0] = vec4(vec3(f), 1.0);
#else
  vec3 attenuation = mix(aoColor, vec3(1.0), f);
#if SSAO_COMPOSITE_MODE == 1
  vec3 specular = min(texelFetch(specularTex, pix, 0).rgb, color.rgb);
  gl_FragData[0] = vec4((color.rgb - specular) * attenuation + specular, color.a);
#else
  gl_FragData[0] = vec4(color.rgb * attenuation, color.a);
#endif
#endif
  gl_FragDepth = d;
}
