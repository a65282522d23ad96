// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: how the occlusion estimators write their raw factor, with the running mean of
// progressive refinement. While the view is still, frame k (1, 2, ...) uses new sample
// rotations and stores A_k = A_{k-1} + (a_k - A_{k-1}) / k = mix(a_k, A_{k-1}, 1 - 1/k), the
// mean of the k frames' estimates: its noise falls as 1/sqrt(k) and it converges to the
// estimator's expectation over all rotations and step offsets. Background pixels are -1 in
// every frame, and stay -1.
//=========================================================================

uniform sampler2D historyTex; // A_{k-1}, bound only when historyWeight > 0
uniform float historyWeight;  // 1 - 1/k; 0 when not refining (or on a new view)

void ssaoWriteAO(ivec2 pix, float ao)
{
  if (historyWeight > 0.0)
  {
    ao = mix(ao, texelFetch(historyTex, pix, 0).r, historyWeight);
  }
  gl_FragData[0] = vec4(ao, 0.0, 0.0, 1.0);
}
