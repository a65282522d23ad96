//VTK::System::Dec
//=========================================================================
// vtkSSAO: composite into the renderer's framebuffer. Multiplies the lit colour by the
// occlusion factor (or shows the factor in gray) and restores the opaque scene's depth, so
// translucent geometry, volumes and later passes depth-test against it.
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D colorTex;
uniform sampler2D aoTex;   // raw factor (R), -1 on background
uniform sampler2D blurTex; // (sum, count) of the horizontal blur segments
uniform int blur;          // 1: finish the tile blur (vertical half), 0: raw factor
uniform sampler2D depthTex;
// 1 when the renderer does not erase: its background pixels are left as they are
uniform int keepBackground;

void main()
{
  // the G-buffer matches the viewport texel for texel; the textures use nearest filtering
  float d = texture(depthTex, texCoord).r;
  vec4 color = texture(colorTex, texCoord);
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
  ivec2 size = textureSize(aoTex, 0);
  ivec2 pix = ivec2(texCoord * vec2(size));
  float ao = texelFetch(aoTex, pix, 0).r;
  if (blur != 0)
  {
    // vertical half of the separable tile blur: sums and counts of the row segments
    vec2 acc = vec2(0.0);
    for (int y = -SSAO_NOISE_SIZE / 2; y < SSAO_NOISE_SIZE / 2; ++y)
    {
      acc += texelFetch(blurTex, ivec2(pix.x, clamp(pix.y + y, 0, size.y - 1)), 0).rg;
    }
    ao = acc.y > 0.0 ? acc.x / acc.y : ao;
  }
  // the horizon estimator's raw values may exceed 1 (see vtkSSAOHorizonFS.glsl)
  ao = clamp(ao, 0.0, 1.0);
#if SSAO_OUTPUT_MODE == 1
  gl_FragData[0] = vec4(vec3(ao), 1.0);
#else
  gl_FragData[0] = vec4(color.rgb * ao, color.a);
#endif
  gl_FragDepth = d;
}
