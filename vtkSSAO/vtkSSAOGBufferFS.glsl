//=========================================================================
// vtkSSAO: G-buffer output added to the fragment shaders of the delegate's mappers.
// Inserted after VTK's output declarations; output 1 is the normal target, output 2 the
// view-space z. Colour (output 0) and depth are written by the mapper itself.
//
// View z is stored linearly, in float. The depth buffer holds about 1 - n/|z| (perspective):
// near 1, a 32-bit float resolves steps of 2^-24, so z is known only to 2^-24 |z| / n, which
// for near/far = 1e-6 (n = 1e-5, |z| = 5) is 3 % of z, far more than the AO's bias.
//=========================================================================

//VTK::SSAO::Common

void ssaoWriteGBuffer(vec3 normalVC, float viewZ)
{
  gl_FragData[1] = vec4(ssaoEncodeNormal(normalVC), 0.0, 1.0);
  gl_FragData[2] = vec4(viewZ, 0.0, 0.0, 1.0);
}

// CompositeMode AmbientDiffuseOnly: the specular light of the fragment, left unoccluded by
// the composite.
void ssaoWriteSpecular(vec3 specular)
{
  gl_FragData[3] = vec4(specular, 1.0);
}
