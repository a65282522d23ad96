//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: vertical half of the denoiser as a pass of its own, for AO targets at half
// resolution (SSAO_SCALE 2). At full resolution the composite runs this half itself; at half
// resolution the composite upsamples, and each of its pixels reads up to four AO pixels, so
// the denoised factor is formed once per AO pixel here, and packed with what the upsampling
// weighs it by: (factor, view z, encoded normal) of the AO pixel's G-buffer pixel, one fetch
// per tap instead of three. With blur 0 (Blur off) the raw factor is packed. Background
// stays -1.
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Denoise

uniform sampler2D aoTex; // raw factor, -1 on background
uniform int blur;        // 1: the rows were denoised, finish here; 0: pack the raw factor

void main()
{
  ivec2 a = ivec2(texCoord * vec2(ssaoAOSize())); // AO pixel (texCoord is at its centre)
  float ao = texelFetch(aoTex, a, 0).r;
  ivec2 g = ssaoGBufferPixel(a);
  gl_FragData[0] = vec4(blur != 0 && ao >= 0.0 ? ssaoDenoiseColumn(a, ao) : ao, ssaoSceneZ(g),
    texelFetch(normalTex, g, 0).rg);
}
