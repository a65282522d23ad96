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
uniform sampler2D aoTex;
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
  float ao = texture(aoTex, texCoord).r;
#if SSAO_OUTPUT_MODE == 1
  gl_FragData[0] = vec4(vec3(ao), 1.0);
#else
  gl_FragData[0] = vec4(color.rgb * ao, color.a);
#endif
  gl_FragDepth = d;
}
