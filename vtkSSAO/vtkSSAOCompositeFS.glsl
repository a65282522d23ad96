//VTK::System::Dec
//=========================================================================
// vtkSSAO: composite into the renderer's framebuffer. Finishes the denoiser (vertical half),
// turns the factor into the final one, f = clamp(ao)^intensity, and applies it:
// - SSAO_COMPOSITE_MODE 0: the lit colour times mix(aoColor, 1, f), like VTK's vtkSSAOPass
//   (with aoColor black, colour * f);
// - SSAO_COMPOSITE_MODE 1: only the ambient and diffuse light are occluded, the specular
//   highlights (their own G-buffer target) are added back unchanged:
//   (colour - specular) * mix(aoColor, 1, f) + specular. Ambient occlusion attenuates light
//   arriving from the environment; a highlight is the reflection of one light's direct beam.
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
uniform sampler2D aoTex;   // raw factor (R), -1 on background
uniform sampler2D blurTex; // (weighted sum, sum of weights, encoded normal) of the segments
uniform int blur;          // 1: finish the denoiser (vertical half), 0: raw factor
uniform float intensity;   // exponent of the factor
uniform vec3 aoColor;      // what fully occluded light turns into (black: none of it)
#if SSAO_COMPOSITE_MODE == 1
uniform sampler2D specularTex;
#endif
// 1 when the renderer does not erase: its background pixels are left as they are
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
  float ao = texelFetch(aoTex, pix, 0).r;
  if (blur != 0 && ao >= 0.0)
  {
    // vertical half of the separable denoiser: the row segments' sums, weighted by their
    // centres' agreement with this pixel (a segment without weight is background)
    ssaoDenoiseCentre centre = ssaoDenoiseCentreAt(pix, vec2(0.0, 1.0));
    vec2 acc = vec2(0.0);
    for (int y = -SSAO_NOISE_SIZE / 2; y < SSAO_NOISE_SIZE / 2; ++y)
    {
      ivec2 q = ivec2(pix.x, clamp(pix.y + y, 0, size.y - 1));
      vec4 segment = texelFetch(blurTex, q, 0);
      acc += ssaoDenoiseWeight(centre, q, float(q.y - pix.y), segment.ba,
               segment.y > 0.0 ? 1.0 : -1.0) * segment.rg;
    }
    ao = acc.y > 0.0 ? acc.x / acc.y : ao;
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
