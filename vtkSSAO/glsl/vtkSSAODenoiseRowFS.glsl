//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: first, horizontal half of the denoiser of the raw occlusion factor over one tile of
// the rotation noise (SSAO_NOISE_SIZE^2 pixels, offsets -SSAO_NOISE_SIZE/2 ..
// SSAO_NOISE_SIZE/2-1), so that every output pixel averages each of the tile's rotations once
// (Chapman 2011, "SSAO Tutorial"). Separable: this pass writes the weighted sum and the sum of
// weights of its row segment, the composite combines the column of segments and divides.
// The weights (vtkSSAODenoiseLib.glsl) stop at silhouettes and creases (SSAO_DENOISER 1, the
// default) or are 1 (box filter, SSAO_DENOISER 0); background pixels (raw factor written as
// -1) never count: they carry no occlusion and would brighten silhouettes. It runs on the AO
// targets' grid (half the G-buffer's at SSAO_SCALE 2), guided by each AO pixel's G-buffer
// pixel.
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
  ivec2 pix = ivec2(texCoord * vec2(ssaoAOSize())); // AO pixel (texCoord is at its centre)
  if (texelFetch(aoTex, pix, 0).r < 0.0)
  {
    gl_FragData[0] = vec4(0.0, 0.0, ssaoNoGBuffer); // background: no weight
    return;
  }
  ivec2 g = ssaoGBufferPixel(pix);
  ssaoDenoiseCentre centre = ssaoDenoiseCentreAt(g, vec2(1.0, 0.0));
  int last = ssaoAOSize().x - 1;
  int start = ssaoDenoiseWindowStart(pix.x, last);
  vec2 acc = vec2(0.0);
  for (int k = 0; k < SSAO_NOISE_SIZE; ++k)
  {
    ivec2 q = ivec2(min(start + k, last), pix.y);
    ivec2 gq = ssaoGBufferPixel(q);
    float ao = texelFetch(aoTex, q, 0).r;
    float w = ssaoDenoiseWeight(centre, gq, float(gq.x - g.x), texelFetch(normalTex, gq, 0).rg, ao);
    acc += vec2(w * ao, w);
  }
  // the centre's encoded normal travels with its sums to the vertical half
  gl_FragData[0] = vec4(acc, centre.e);
}
