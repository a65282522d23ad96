// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: G-buffer output added to the fragment shaders of the delegate's mappers.
// Inserted after VTK's output declarations; output 1 is the normal target, output 2 the
// view-space z and the depth of solid behind the surface. Colour (output 0) and depth are
// written by the mapper itself, except where the depth buffer is too coarse for the clipping
// range (SSAO_FRONT_FACES_FIRST): there the back faces of solids move a few depth steps back,
// so that a wall's front face wins the depth test against its own back face.
//
// View z is stored linearly, in float. The depth buffer holds about 1 - n/|z| (perspective):
// near 1, a 32-bit float resolves steps of 2^-24, so z is known only to 2^-24 |z| / n, which
// for near/far = 1e-6 (n = 1e-5, |z| = 5) is 3 % of z, far more than the AO's bias.
//=========================================================================

//VTK::SSAO::Common

// Depth of solid behind this prop's surface, view units (vtkSSAORenderPass::SolidDetection,
// SOLID()): 0 for a shell, SSAO_UNLIMITED_SOLID_DEPTH for a solid of unknown thickness. In
// the hidden sides' draw (BackFaceDepth) its sign tells whether the space behind the hidden
// side is open (positive) or may hold more of the solid (negative), for the AO shader.
uniform float ssaoSolidDepth;
// 1 / vtkSSAORenderPass's unit of length for the shaders (a power of two near R): the G-buffer
// holds view z in that unit, as ssaoSolidDepth is given, so that the AO shaders' products of
// lengths stay in float range at any scale of the scene.
uniform float ssaoInverseUnit;

#ifdef SSAO_PEEL
// DepthPeeledThickness: in the second depth layer's draw (ssaoPeel 1) only fragments behind
// the G-buffer's view z at their pixel pass, by more than 1e-5 of |z| (a surface and its own
// second draw differ by rounding at most; float resolves 6e-8 of |z|), and the depth test
// keeps the nearest of them: the surface behind the visible one, where its solid ends.
uniform int ssaoPeel;
uniform sampler2D ssaoFrontViewZ;
#endif

// normalize(v) where v's squared length would leave float range: VTK's normals of a scene of
// about 1e19 or more, or 1e-19 or less, are scaled by the matrices' scale (or are products of
// screen derivatives), their squares overflow or underflow and normalize returns NaN or 0
// (vtkSSAORenderPass substitutes this for VTK's normalize of the fragment's normal, in the
// G-buffer's draw). Elsewhere v itself, so that the result is normalize's, bit for bit.
vec3 ssaoRobustNormalize(vec3 v)
{
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  return normalize(m > 1e18 || (m < 1e-18 && m > 0.0) ? v / m : v);
}

// cross(a, b) of vectors whose product would leave float range (VTK's normal from the screen
// derivatives of the position), each scaled as in ssaoRobustNormalize: the same direction.
vec3 ssaoRobustCross(vec3 a, vec3 b)
{
  float ma = max(max(abs(a.x), abs(a.y)), abs(a.z));
  float mb = max(max(abs(b.x), abs(b.y)), abs(b.z));
  return ma > 1e18 || mb > 1e18 || (ma < 1e-18 && ma > 0.0) || (mb < 1e-18 && mb > 0.0)
    ? cross(a / ma, b / mb)
    : cross(a, b);
}

void ssaoWriteGBuffer(vec3 normalVC, float viewZVC)
{
  float viewZ = viewZVC * ssaoInverseUnit;
#ifdef SSAO_PEEL
  if (ssaoPeel != 0)
  {
    float front = texelFetch(ssaoFrontViewZ, ivec2(gl_FragCoord.xy), 0).r;
    if (!(viewZ < front - 1e-5 * abs(front)))
    {
      discard;
    }
  }
#endif
#ifdef SSAO_FRONT_FACES_FIRST
  // coarse depth (SSAO_COARSE_DEPTH): a solid's back face yields to its front face
  gl_FragDepth = gl_FrontFacing || ssaoSolidDepth == 0.0
    ? gl_FragCoord.z
    : min(gl_FragCoord.z + SSAO_FRONT_FACE_STEPS * exp2(-24.0), 1.0);
#endif
  gl_FragData[1] = vec4(ssaoEncodeNormal(normalVC), 0.0, 1.0);
  gl_FragData[2] = vec4(viewZ, ssaoSolidDepth, 0.0, 1.0);
}

// CompositeMode AmbientDiffuseOnly: the specular light of the fragment, left unoccluded by
// the composite.
void ssaoWriteSpecular(vec3 specular)
{
  gl_FragData[3] = vec4(specular, 1.0);
}
