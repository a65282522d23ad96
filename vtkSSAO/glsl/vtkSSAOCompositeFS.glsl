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
// At half or quarter resolution (SSAO_SCALE 2 or 4) the factor comes from the upsampling pass
// instead (vtkSSAOUpsampleFS.glsl).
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
uniform sampler2D aoTex;   // SSAO_SCALE 1: the raw factor (R), -1 on background; SSAO_SCALE
                           // 2 or 4: the upsampled factors of 2x2 blocks (RGBA), or the AO
                           // pixels'
uniform int upsampled;     // SSAO_SCALE 2 or 4: 1 when aoTex is the upsampling pass's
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
    // the upsampling pass's factors of the four pixels of a 2x2 block, one per channel, on
    // the half-resolution grid whatever the scale (vtkSSAOUpsampleFS.glsl); without it, the
    // AO pixel's own (nearest) factor
    ivec2 a = pix / 2;
    ivec2 odd = pix - a * 2;
    vec4 block = texelFetch(aoTex, upsampled != 0 ? a : pix / SSAO_SCALE, 0);
    ao = upsampled != 0 ? dot(block, vec4(equal(ivec4(0, 1, 2, 3), ivec4(odd.x + 2 * odd.y))))
                        : (block.r >= 0.0 ? block.r : 1.0);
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
