//=========================================================================
// vtkSSAO: G-buffer output added to the fragment shaders of the delegate's mappers.
// Inserted after VTK's output declarations; output 1 is the normal target. Colour
// (output 0) and depth are written by the mapper itself.
//=========================================================================

//VTK::SSAO::Common

void ssaoWriteGBuffer(vec3 normalVC)
{
  gl_FragData[1] = vec4(ssaoEncodeNormal(normalVC), 0.0, 1.0);
}
