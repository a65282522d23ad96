// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: edge-stopping weights of the denoiser, shared by its two separable halves (the
// horizontal pass and the vertical half in the composite). Cross-bilateral filtering
// (Eisemann and Durand 2004; Petschnigg et al. 2004) guided by the G-buffer, with the
// geometric edge-stopping functions of Dammertz et al., "Edge-Avoiding A-Trous Wavelet
// Transform for fast Global Illumination Filtering", HPG 2010: a neighbour q of the centre p
// counts with
//   w(q) = max(0, 1 - |n_p . (P_q - P_p)| / tau) * max(0, 1 - 2 |oct(n_q) - oct(n_p)|_1)
// - the distance of q's position from p's tangent plane (not the depth difference, so that a
//   plane seen at a grazing angle is smoothed along its whole extent), with tau = 0.1 R:
//   across a silhouette the depth jumps by far more, and AO varies on the scale of R;
// - the agreement of the normals, in their octahedral encoding (zero from a crease of about
//   45 degrees on).
// Each tap reads one z and one encoded normal (in the vertical half, the normal comes with
// the row segment's sums); the centre's plane is prepared once.
// SSAO_DENOISER 0 is the box filter (w = 1 on every non-background pixel).
//=========================================================================

uniform float denoiseInvTolerance; // 1 / tau, view units

// First pixel of the SSAO_NOISE_SIZE-pixel window around pixel i along one axis (offsets
// -SSAO_NOISE_SIZE/2 .. SSAO_NOISE_SIZE/2-1), moved inside [0, last] at the image's borders.
// Consecutive pixels hold each of the tile's rotations once, so the window always averages
// all of them; a window clamped at the border would count the border pixel's rotation several
// times and leave the estimator's per-rotation scatter (up to 0.4 for the horizon method on an
// open plane) in the border pixels.
int ssaoDenoiseWindowStart(int i, int last)
{
  return clamp(i - SSAO_NOISE_SIZE / 2, 0, max(last + 1 - SSAO_NOISE_SIZE, 0));
}

// The centre of the filter along one axis (`axis`, (1, 0) or (0, 1)): its tangent plane in a
// form that gives the plane distance of a neighbour at offset k pixels along the axis from
// that neighbour's z alone. With ssaoViewPosition(s, z) = (z alpha(s) + beta(s), z), alpha
// and beta affine in s, the plane distance is n . (X_q - P) = z_q A(k) + B(k), with
// A(k) = n.xy . alpha(s_q) + n.z and B(k) = n.xy . beta(s_q) - n . P, both affine in k. Its
// encoded normal is compared with the neighbours' as it is stored (octahedral coordinates
// are close to an equal-area map of the visible hemisphere: their L1 distance grows with the
// angle, about 0.5 at 45 degrees).
struct ssaoDenoiseCentre
{
  vec2 a; // A(0), dA/dk
  vec2 b; // B(0), dB/dk
  vec2 e; // encoded normal
  bool hasNormal;
};

ssaoDenoiseCentre ssaoDenoiseCentreAt(ivec2 pix, vec2 axis)
{
  ssaoDenoiseCentre c;
  vec2 s = vec2(pix) + 0.5;
  vec3 p = ssaoViewPosition(s, ssaoSceneZ(pix));
  c.e = texelFetch(normalTex, pix, 0).rg;
  c.hasNormal = ssaoHasNormal(c.e);
  // pixels drawn without normals (lines, points) are filtered by depth along v only
  vec3 n = c.hasNormal ? ssaoDecodeNormal(c.e) : ssaoViewDirection(p);
  vec2 diag = vec2(projMatrix[0][0], projMatrix[1][1]);
  vec2 ndc = 2.0 * s / vec2(size) - 1.0;
  vec2 alpha = (ndc * projMatrix[2][3] - vec2(projMatrix[2][0], projMatrix[2][1])) / diag;
  vec2 beta = (ndc * projMatrix[3][3] - vec2(projMatrix[3][0], projMatrix[3][1])) / diag;
  vec2 step = 2.0 * axis / (vec2(size) * diag);
  c.a = vec2(dot(n.xy, alpha) + n.z, dot(n.xy, step * projMatrix[2][3]));
  c.b = vec2(dot(n.xy, beta) - dot(n, p), dot(n.xy, step * projMatrix[3][3]));
  return c;
}

// The edge-stopping weight w(q) above of a neighbour at distance planeDistance from the
// centre's tangent plane, with encoded normal e, for a centre with encoded normal ce (the
// normals are compared only when both pixels have one). Shared by the denoiser and the
// half-resolution upsampling of the composite.
float ssaoEdgeWeight(float planeDistance, bool centreHasNormal, vec2 ce, vec2 e)
{
  float depthWeight = max(0.0, 1.0 - abs(planeDistance) * denoiseInvTolerance);
  float normalWeight =
    centreHasNormal && ssaoHasNormal(e) ? max(0.0, 1.0 - 2.0 * dot(abs(e - ce), vec2(1.0))) : 1.0;
  return depthWeight * normalWeight;
}

// Weight of the neighbour at G-buffer pixel q, k pixels from the centre c along its axis,
// with encoded normal e; `ao` is q's factor (negative on background, which gets no weight).
float ssaoDenoiseWeight(ssaoDenoiseCentre c, ivec2 q, float k, vec2 e, float ao)
{
#if SSAO_DENOISER == 1
  float planeDistance = ssaoSceneZ(q) * (c.a.x + k * c.a.y) + c.b.x + k * c.b.y;
  float w = ssaoEdgeWeight(planeDistance, c.hasNormal, c.e, e);
  // (a background neighbour's z is -3e38, its plane distance possibly not a number: the
  // select drops it)
  return ao >= 0.0 && w > 0.0 ? w : 0.0;
#else
  return ao >= 0.0 ? 1.0 : 0.0;
#endif
}

uniform sampler2D blurTex; // (weighted sum, sum of weights, encoded normal) of the row segments

// Vertical half of the separable denoiser at AO pixel a with raw factor ao >= 0: the row
// segments' sums, weighted by their centres' agreement with a's G-buffer pixel (a segment
// without weight is background).
float ssaoDenoiseColumn(ivec2 a, float ao)
{
  ivec2 g = ssaoGBufferPixel(a);
  ssaoDenoiseCentre centre = ssaoDenoiseCentreAt(g, vec2(0.0, 1.0));
  int last = ssaoAOSize().y - 1;
  int start = ssaoDenoiseWindowStart(a.y, last);
  vec2 acc = vec2(0.0);
  for (int k = 0; k < SSAO_NOISE_SIZE; ++k)
  {
    ivec2 q = ivec2(a.x, min(start + k, last));
    ivec2 gq = ssaoGBufferPixel(q);
    vec4 segment = texelFetch(blurTex, q, 0);
    acc += ssaoDenoiseWeight(centre, gq, float(gq.y - g.y), segment.ba,
             segment.y > 0.0 ? 1.0 : -1.0) * segment.rg;
  }
  return acc.y > 0.0 ? acc.x / acc.y : ao;
}
