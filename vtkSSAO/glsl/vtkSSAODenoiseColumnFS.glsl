//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: vertical half of the denoiser as a pass of its own, for AO targets at half
// resolution (SSAO_SCALE 2). At full resolution the composite runs this half itself; at half
// resolution the upsampling pass reads each AO pixel for up to four G-buffer pixels, so the
// denoised factor is formed once per AO pixel here. Background stays -1.
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Denoise

uniform sampler2D aoTex; // raw factor, -1 on background

void main()
{
  ivec2 a = ivec2(texCoord * vec2(ssaoAOSize())); // AO pixel (texCoord is at its centre)
  float ao = texelFetch(aoTex, a, 0).r;
  gl_FragData[0] = vec4(ao >= 0.0 ? ssaoDenoiseColumn(a, ao) : ao, 0.0, 0.0, 1.0);
}
