//VTK::System::Dec
//=========================================================================
// vtkSSAO: first, horizontal half of the blur of the raw occlusion factor over one tile of
// the rotation noise (SSAO_NOISE_SIZE^2 pixels, offsets -SSAO_NOISE_SIZE/2 ..
// SSAO_NOISE_SIZE/2-1), so that every output pixel averages each of the tile's rotations once
// (Chapman 2011, "SSAO Tutorial"). The box filter is separable when the sums and the counts
// of valid pixels are carried separately: this pass writes (sum, count) of its row segment,
// the composite adds the column of segments and divides. Background pixels (raw factor
// written as -1) are left out: they carry no occlusion and would brighten silhouettes.
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D aoTex;

void main()
{
  ivec2 size = textureSize(aoTex, 0);
  ivec2 pix = ivec2(texCoord * vec2(size));
  float sum = 0.0;
  float count = 0.0;
  for (int x = -SSAO_NOISE_SIZE / 2; x < SSAO_NOISE_SIZE / 2; ++x)
  {
    float ao = texelFetch(aoTex, ivec2(clamp(pix.x + x, 0, size.x - 1), pix.y), 0).r;
    if (ao >= 0.0)
    {
      sum += ao;
      count += 1.0;
    }
  }
  gl_FragData[0] = vec4(sum, count, 0.0, 1.0);
}
