//VTK::System::Dec
//=========================================================================
// vtkSSAO: blur of the raw occlusion factor over one tile of the rotation noise
// (SSAO_NOISE_SIZE^2 pixels, offsets -SSAO_NOISE_SIZE/2 .. SSAO_NOISE_SIZE/2-1), so that every
// output pixel averages each of the tile's rotations once (Chapman 2011, "SSAO Tutorial").
// Background pixels (depth 1) are left out of the average: they carry no occlusion and
// would brighten silhouettes.
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D aoTex;
uniform sampler2D depthTex;

void main()
{
  // pixel of the G-buffer under this fragment (texCoord is at the pixel centre)
  ivec2 pix = ivec2(texCoord * vec2(textureSize(aoTex, 0)));
  ivec2 maxPix = textureSize(aoTex, 0) - ivec2(1);
  float sum = 0.0;
  float count = 0.0;
  for (int y = -SSAO_NOISE_SIZE / 2; y < SSAO_NOISE_SIZE / 2; ++y)
  {
    for (int x = -SSAO_NOISE_SIZE / 2; x < SSAO_NOISE_SIZE / 2; ++x)
    {
      ivec2 q = clamp(pix + ivec2(x, y), ivec2(0), maxPix);
      if (texelFetch(depthTex, q, 0).r < 1.0)
      {
        sum += texelFetch(aoTex, q, 0).r;
        count += 1.0;
      }
    }
  }
  gl_FragData[0] = vec4(count > 0.0 ? sum / count : texelFetch(aoTex, pix, 0).r, 0.0, 0.0, 1.0);
}
