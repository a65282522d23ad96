//VTK::System::Dec
//=========================================================================
// vtkSSAO: first, horizontal half of the denoiser of the raw occlusion factor over one tile of
// the rotation noise (SSAO_NOISE_SIZE^2 pixels, offsets -SSAO_NOISE_SIZE/2 ..
// SSAO_NOISE_SIZE/2-1), so that every output pixel averages each of the tile's rotations once
// (Chapman 2011, "SSAO Tutorial"). Separable: this pass writes the weighted sum and the sum of
// weights of its row segment, the composite combines the column of segments and divides.
// The weights (vtkSSAODenoise.glsl) stop at silhouettes and creases (SSAO_DENOISER 1, the
// default) or are 1 (box filter, SSAO_DENOISER 0); background pixels (raw factor written as
// -1) never count: they carry no occlusion and would brighten silhouettes.
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Denoise

uniform sampler2D aoTex;

void main()
{
  ivec2 pix = ivec2(texCoord * vec2(size));
  if (texelFetch(aoTex, pix, 0).r < 0.0)
  {
    gl_FragData[0] = vec4(0.0, 0.0, ssaoNoGBuffer); // background: no weight
    return;
  }
  ssaoDenoiseCentre centre = ssaoDenoiseCentreAt(pix, vec2(1.0, 0.0));
  vec2 acc = vec2(0.0);
  for (int x = -SSAO_NOISE_SIZE / 2; x < SSAO_NOISE_SIZE / 2; ++x)
  {
    ivec2 q = ivec2(clamp(pix.x + x, 0, size.x - 1), pix.y);
    float ao = texelFetch(aoTex, q, 0).r;
    float w = ssaoDenoiseWeight(centre, q, float(q.x - pix.x), texelFetch(normalTex, q, 0).rg, ao);
    acc += vec2(w * ao, w);
  }
  // the centre's encoded normal travels with its sums to the vertical half
  gl_FragData[0] = vec4(acc, centre.e);
}
