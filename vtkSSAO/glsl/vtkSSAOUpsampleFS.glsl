//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: joint-bilateral upsampling (Kopf, Cohen, Lischinski, Uyttendaele, "Joint Bilateral
// Upsampling", SIGGRAPH 2007) of AO computed on a coarser grid (SSAO_SCALE 2 or 4): AO pixel a
// holds the occlusion of G-buffer pixel SSAO_SCALE a (a lattice point). This pass runs on the
// half-resolution grid whatever the scale: invocation b writes the factors of the four
// G-buffer pixels 2b + (i, j), i, j in {0, 1}, into the four channels (x: (0, 0), y: (1, 0),
// z: (0, 1), w: (1, 1)); the composite reads one texel per pixel. A pixel takes each of the
// four lattice points around it with its bilinear weight times the denoiser's edge-stopping
// weight (ssaoEdgeWeight: distance from the pixel's tangent plane, agreement of the
// normals), so that AO does not cross silhouettes or creases; a pixel on the lattice keeps
// its own factor. When none agrees (the pixel is on a thin feature that no lattice point
// hit), the lattice point closest to its tangent plane is taken; with only background
// around, the pixel is left unoccluded. Each lattice point is read once per invocation for
// the four pixels around it (the composite, at full resolution, would read it for each).
//=========================================================================

//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Denoise

#if SSAO_SCALE != 2 && SSAO_SCALE != 4
#error "the upsampling pass is for SSAO_SCALE 2 and 4"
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
  c.nearestDistance = SSAO_HUGE;
}

// Adds lattice point l with bilinear weight `bilinear` (a point of weight 0 is left out, of
// the closest point too).
void ssaoAddLatticePoint(inout ssaoChild c, ssaoLatticePoint l, float bilinear)
{
  float distance = abs(dot(c.n, l.p - c.p));
  float w = bilinear * ssaoEdgeWeight(distance, c.hasNormal, c.e, l.e);
  // (background: ao < 0, its distance possibly not a number; both selects drop it)
  bool valid = l.ao >= 0.0 && bilinear > 0.0;
  c.acc += valid && w > 0.0 ? vec2(w * l.ao, w) : vec2(0.0);
  bool closer = valid && distance < c.nearestDistance;
  c.nearest = closer ? l.ao : c.nearest;
  c.nearestDistance = closer ? distance : c.nearestDistance;
}

float ssaoChildFactor(ssaoChild c)
{
  return c.acc.y > 0.0 ? c.acc.x / c.acc.y : c.nearest;
}

#if SSAO_SCALE == 4
// The factor of G-buffer pixel `pix` at bilinear position f in [0, 1)^2 of the lattice cell
// (l00, l10, l01, l11).
float ssaoCellFactor(ivec2 pix, vec2 f, ssaoLatticePoint l00, ssaoLatticePoint l10,
  ssaoLatticePoint l01, ssaoLatticePoint l11)
{
  ssaoChild c;
  ssaoChildAt(pix, c);
  vec2 g = 1.0 - f;
  ssaoAddLatticePoint(c, l00, g.x * g.y);
  ssaoAddLatticePoint(c, l10, f.x * g.y);
  ssaoAddLatticePoint(c, l01, g.x * f.y);
  ssaoAddLatticePoint(c, l11, f.x * f.y);
  return ssaoChildFactor(c);
}
#endif

void main()
{
  ivec2 b = ivec2(texCoord * vec2((size + 1) / 2)); // half-resolution pixel (at its centre)
  ivec2 last = ssaoAOSize() - ivec2(1);
  ivec2 g = 2 * b; // the block's first G-buffer pixel
  // the lattice points around the four pixels (at the last row or column, a point beyond it
  // is the last one again: counted twice, it weighs as once)
  ivec2 a = g / SSAO_SCALE;
  ssaoLatticePoint l00, l10, l01, l11;
  ssaoLatticeAt(a, l00);
  ssaoLatticeAt(min(a + ivec2(1, 0), last), l10);
  ssaoLatticeAt(min(a + ivec2(0, 1), last), l01);
  ssaoLatticeAt(min(a + ivec2(1, 1), last), l11);
#if SSAO_SCALE == 2
  // the block's first pixel is the lattice point; the others lie halfway between two or four
  // points, all of equal bilinear weight
  ssaoChild c10;
  ssaoChildAt(g + ivec2(1, 0), c10);
  ssaoAddLatticePoint(c10, l00, 1.0);
  ssaoAddLatticePoint(c10, l10, 1.0);
  ssaoChild c01;
  ssaoChildAt(g + ivec2(0, 1), c01);
  ssaoAddLatticePoint(c01, l00, 1.0);
  ssaoAddLatticePoint(c01, l01, 1.0);
  ssaoChild c11;
  ssaoChildAt(g + ivec2(1, 1), c11);
  ssaoAddLatticePoint(c11, l00, 1.0);
  ssaoAddLatticePoint(c11, l10, 1.0);
  ssaoAddLatticePoint(c11, l01, 1.0);
  ssaoAddLatticePoint(c11, l11, 1.0);
  // the lattice pixel's own factor (a pixel without one is left unoccluded)
  gl_FragData[0] = vec4(l00.ao >= 0.0 ? l00.ao : 1.0, ssaoChildFactor(c10), ssaoChildFactor(c01),
    ssaoChildFactor(c11));
#else
  // SSAO_SCALE 4: the block lies in one lattice cell, at offset 0 or 2 pixels of the 4 along
  // each axis; its pixels at bilinear positions f0 + (i, j) / 4
  vec2 f0 = vec2(g - SSAO_SCALE * a) / float(SSAO_SCALE);
  const float q = 1.0 / float(SSAO_SCALE);
  gl_FragData[0] = vec4(ssaoCellFactor(g, f0, l00, l10, l01, l11),
    ssaoCellFactor(g + ivec2(1, 0), f0 + vec2(q, 0.0), l00, l10, l01, l11),
    ssaoCellFactor(g + ivec2(0, 1), f0 + vec2(0.0, q), l00, l10, l01, l11),
    ssaoCellFactor(g + ivec2(1, 1), f0 + vec2(q, q), l00, l10, l01, l11));
#endif
}
