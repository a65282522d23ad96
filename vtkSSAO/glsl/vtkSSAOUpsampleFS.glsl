//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: joint-bilateral upsampling (Kopf, Cohen, Lischinski, Uyttendaele, "Joint Bilateral
// Upsampling", SIGGRAPH 2007) of AO computed at half resolution (SSAO_SCALE 2), on the AO
// grid: AO pixel b holds the occlusion of G-buffer pixel 2b (a lattice point), and this pass
// writes the factors of the four G-buffer pixels 2b + (i, j), i, j in {0, 1}, into the four
// channels (x: (0, 0), y: (1, 0), z: (0, 1), w: (1, 1)); the composite reads one texel per
// pixel. A pixel on the lattice keeps its own factor; one halfway between two or four
// lattice points takes each of them with its bilinear weight (equal: they are equidistant)
// times the denoiser's edge-stopping weight (ssaoEdgeWeight: distance from the pixel's
// tangent plane, agreement of the normals), so that AO does not cross silhouettes or
// creases. When none agrees (the pixel is on a thin feature that no lattice point hit), the
// lattice point closest to its tangent plane is taken; with only background around, the
// pixel is left unoccluded. Formed once per AO pixel, each lattice point read once for the
// four pixels around it (the composite, at full resolution, would read it up to four times).
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Denoise

#if SSAO_SCALE != 2
#error "the upsampling pass is for SSAO_SCALE 2"
#endif

uniform sampler2D aoTex; // the factor (R), -1 on background: denoised by the column pass,
                         // raw when Blur is off

// A lattice point: its factor, view-space position and encoded normal. (The structures are
// filled through out parameters: Mesa 22's GLSL compiler returned this one by value with
// wrong members.)
struct ssaoLatticePoint
{
  vec3 p;
  vec2 e;
  float ao;
};

void ssaoLatticeAt(ivec2 a, out ssaoLatticePoint l)
{
  ivec2 g = ssaoGBufferPixel(a);
  l.ao = texelFetch(aoTex, a, 0).r;
  l.p = ssaoViewPosition(vec2(g) + 0.5, ssaoSceneZ(g));
  l.e = texelFetch(normalTex, g, 0).rg;
}

// A G-buffer pixel between lattice points, and its weighted sums so far.
struct ssaoChild
{
  vec3 p;
  vec3 n;
  vec2 e;
  bool hasNormal;
  vec2 acc;              // (sum of weight x factor, sum of weights)
  float nearest;         // factor of the lattice point closest to the tangent plane
  float nearestDistance; // and its distance
};

void ssaoChildAt(ivec2 pix, out ssaoChild c)
{
  pix = min(pix, size - ivec2(1)); // (beyond the last row or column: never read)
  c.p = ssaoViewPosition(vec2(pix) + 0.5, ssaoSceneZ(pix));
  c.e = texelFetch(normalTex, pix, 0).rg;
  c.hasNormal = ssaoHasNormal(c.e);
  c.n = c.hasNormal ? ssaoDecodeNormal(c.e) : ssaoViewDirection(c.p);
  c.acc = vec2(0.0);
  c.nearest = 1.0;
  c.nearestDistance = 3.0e38;
}

void ssaoAddLatticePoint(inout ssaoChild c, ssaoLatticePoint l)
{
  float distance = abs(dot(c.n, l.p - c.p));
  float w = ssaoEdgeWeight(distance, c.hasNormal, c.e, l.e);
  // (background: ao < 0, its distance possibly not a number; both selects drop it)
  bool valid = l.ao >= 0.0;
  c.acc += valid && w > 0.0 ? vec2(w * l.ao, w) : vec2(0.0);
  bool closer = valid && distance < c.nearestDistance;
  c.nearest = closer ? l.ao : c.nearest;
  c.nearestDistance = closer ? distance : c.nearestDistance;
}

float ssaoChildFactor(ssaoChild c)
{
  return c.acc.y > 0.0 ? c.acc.x / c.acc.y : c.nearest;
}

void main()
{
  ivec2 b = ivec2(texCoord * vec2(ssaoAOSize())); // AO pixel (texCoord is at its centre)
  ivec2 last = ssaoAOSize() - ivec2(1);
  // the lattice points around the four pixels (at the last row or column, a point beyond it
  // is the last one again: counted twice, it weighs as once)
  ssaoLatticePoint l00, l10, l01, l11;
  ssaoLatticeAt(b, l00);
  ssaoLatticeAt(min(b + ivec2(1, 0), last), l10);
  ssaoLatticeAt(min(b + ivec2(0, 1), last), l01);
  ssaoLatticeAt(min(b + ivec2(1, 1), last), l11);
  ivec2 g = SSAO_SCALE * b;
  ssaoChild c10;
  ssaoChildAt(g + ivec2(1, 0), c10);
  ssaoAddLatticePoint(c10, l00);
  ssaoAddLatticePoint(c10, l10);
  ssaoChild c01;
  ssaoChildAt(g + ivec2(0, 1), c01);
  ssaoAddLatticePoint(c01, l00);
  ssaoAddLatticePoint(c01, l01);
  ssaoChild c11;
  ssaoChildAt(g + ivec2(1, 1), c11);
  ssaoAddLatticePoint(c11, l00);
  ssaoAddLatticePoint(c11, l10);
  ssaoAddLatticePoint(c11, l01);
  ssaoAddLatticePoint(c11, l11);
  // the lattice pixel's own factor (a pixel without one is left unoccluded)
  gl_FragData[0] = vec4(l00.ao >= 0.0 ? l00.ao : 1.0, ssaoChildFactor(c10), ssaoChildFactor(c01),
    ssaoChildFactor(c11));
}
