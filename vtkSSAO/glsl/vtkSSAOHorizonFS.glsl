//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: occlusion pass, horizon-based ground-truth AO (GTAO).
// J. Jimenez, X.-C. Wu, A. Pesce, A. Jarabo, "Practical Realtime Strategies for Accurate
// Indirect Occlusion", SIGGRAPH 2016 course (and Intel's XeGTAO, 2021). The cosine-weighted
// visibility V(P) = 1/pi * integral over the hemisphere of v(w) (n . w) dw is written as an
// integral over slices through the view direction v (angle phi about v) of an inner integral
// over the angle h in the slice:
//   V = 1/pi * integral_0^pi  a(phi) dphi,   a = |n_p| * (arc(h0) + arc(h1)),
//   arc(h) = (cos(gamma) + 2 h sin(gamma) - cos(2 h - gamma)) / 4          (paper, eq. 10)
// where n_p is the normal projected into the slice, gamma its angle to v, and h0 <= 0 <= h1
// the horizon angles on both sides: the highest occluder within the radius R found along the
// slice, clamped to the hemisphere around n (gamma -+ pi/2). The slice integral uses
// SSAO_SLICES directions per pixel and SSAO_STEPS samples on each side, rotated and jittered
// per pixel through the 4x4 noise tile (the blur averages the tile) and, when the view is
// still, per frame (progressive refinement averages the frames). Only occluders within R
// count (binary visibility within R, as the ray-traced reference), with a short falloff at R.
// Perspective and parallel projections: v is -p normalised or +z, and the slice directions
// are screen directions in both.
//
// docs/design.md ("The horizon method in detail") explains the rest: the thickness heuristic, the
// solid slabs and their measured ends, the compile-time switches, the visibility bitmask
// (SSAO_BITMASK, ssaoBitmaskSide) and the cost per step.
//=========================================================================

// Compile-time switches (slices and steps), substituted by vtkSSAORenderPass.
//VTK::SSAO::Settings

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Output

uniform sampler2D noiseTex;
uniform float radius;          // R, view units (vtkSSAORenderPass's unit for the shaders)
uniform float bias;            // view units: how far occluders must rise above the tangent plane
uniform float maxScreenRadius; // cap of R's projection, pixels: cost bound for close-ups
uniform float thinOccluderCompensation; // c of the thickness heuristic, [0, 1]
uniform float thickness;       // occluder thickness T, view units (horizon: 0 is off)
uniform vec2 frameJitter;      // per-frame offsets of the slice angle and step positions
#ifdef SSAO_BACK_LAYER
// DepthPeeledThickness: view z of the nearest surface behind the visible one,
// SSAO_NOTHING_BEHIND where there is none (a slab then has no depth)
uniform sampler2D backZTex;
#endif
#ifdef SSAO_BACK_FACES
// BackFaceDepth: view z of the nearest hidden side of a solid at each pixel,
// -SSAO_NO_HIDDEN_SIDE where none was drawn
uniform sampler2D backFacesTex;
#endif


// arccos(x) for x in [-1, 1]: Abramowitz and Stegun 4.4.45, |error| <= 6.7e-5 rad.
float ssaoFastAcos(float x)
{
  float a = min(abs(x), 1.0);
  float r = sqrt(1.0 - a) * (1.5707288 + a * (-0.2121144 + a * (0.0742610 - 0.0187293 * a)));
  return x >= 0.0 ? r : SSAO_PI - r;
}

// Distance along `dir` from `c` (pixel coordinates) at which the slice leaves the viewport
// [0, size)^2: samples at larger distances are off screen.
float ssaoExitDistance(vec2 c, vec2 dir)
{
  vec2 room = vec2(dir.x >= 0.0 ? float(size.x) - c.x : c.x, dir.y >= 0.0 ? float(size.y) - c.y : c.y);
  vec2 d = abs(dir);
  return min(d.x > 1e-6 ? room.x / d.x : 1e30, d.y > 1e-6 ? room.y / d.y : 1e30);
}

// The step-th sample of one side of a slice: its view position q. For a given z, a sample's
// view position is (z * (alpha + t dAlpha) + beta + t dBeta, z) at distance t (pixels) from P
// along the slice (ssaoViewPosition is affine in the pixel coordinates for a fixed z). The
// stored z belongs to the centre of the texel the sample falls in, up to half a pixel away
// (offset e); it is carried to the sample's exact position with the slope of P's tangent plane
// (`gradient`, ssaoPlaneGradient): exact for P's own plane, which then never occludes itself,
// and elsewhere an error of at most half a texel of the difference of the two slopes, of
// either sign, but never nearer to the eye by more than the bias. (A one-sided push-back by
// half a texel of P's slope, used before, lowered every occluder and biased the AO bright.)
// False when the sample is off screen or its carried z is beyond infinity. `solidDepth` is
// the depth of solid behind the texel's surface (view units, 0 for a shell).
bool ssaoSliceSample(int step, vec2 c, vec2 dir, float exitDistance, vec2 alpha, vec2 beta,
  vec2 dAlpha, vec2 dBeta, vec2 gradient, float screenRadius, float stepJitter, out vec3 q,
  out ivec2 texel, out float texelZ, out float solidDepth)
{
  // distances from 1 pixel to R. The horizon search spaces them evenly: the reference counts
  // an occluder anywhere within R, and a horizon peak between two samples is missed (too
  // bright by the samples' spacing). The bitmask keeps the squared spacing: its thin
  // occluders are found near P (docs/findings.md measured both).
  float u = (float(step) + stepJitter) / float(SSAO_STEPS);
#ifdef SSAO_BITMASK
  u *= u;
#endif
  float t = 1.0 + u * (screenRadius - 1.0);
  // the texel's z, carried from its centre to the sample: 1/z (perspective) or z (parallel)
  // changes by gradient . e on a plane (ssaoPushBack's z' = (z - push.y) / (1 + push.x z)
  // for a shift gradient . e, of either sign); never more than the bias towards the eye (a
  // larger z is closer), so that where P's plane is seen nearly edge-on (a silhouette) the
  // steep slope cannot pull a farther surface in front
  vec2 s = c + t * dir;
  vec2 push = ssaoPushBack(dot(gradient, fract(s) - 0.5));
  texel = clamp(ivec2(s), ivec2(0), size - ivec2(1));
  vec2 zs = texelFetch(viewZTex, texel, 0).rg;
  texelZ = zs.r;
  solidDepth = zs.g;
  float den = 1.0 + push.x * texelZ;
  float z = min((texelZ - push.y) / den, texelZ + bias);
  q = vec3(z * (alpha + t * dAlpha) + beta + t * dBeta, z);
  return t < exitDistance && den > 0.0;
}

// Consecutive samples belong to one surface when their depth difference is below the
// thickness or below this many times their lateral distance (a surface seen up to 85 degrees
// from face-on); the surface between them hides the directions between their fronts. Larger
// depth steps are edges in front of farther surfaces, where only the thickness hides (the
// value is docs/findings.md's, measured on the hard cases).
const float ssaoSurfaceSlope = 12.0;

// "No previous sample" for the chains of consecutive samples: infinitely far along the eye ray,
// so that no sample joins it.
const vec3 ssaoNoSample = vec3(0.0, 0.0, 1e30);

// The cosine-weighted measure of one side of a slice from v to the angle a = arccos(x):
// A(a) = integral_0^a sin(t) cos(t - g) dt = (cos g + 2 a sin g - cos(2 a - g)) / 4 (eq. 10 of
// the GTAO paper), g = +-gamma the normal's angle towards this side; a is clamped to the
// tangent plane pi/2 + g (cos = -sin g), beyond which A would fall again. The horizon
// method's visible arc of a side and the bitmask's sectors both use it.
float ssaoSideMeasure(float x, float cosG, float sinG, float g)
{
  x = max(x, -sinG);
  float s = sqrt(max(1.0 - x * x, 0.0));
  float cos2 = (2.0 * x * x - 1.0) * cosG + 2.0 * s * x * sinG; // cos(2 a - g)
  return (cosG + 2.0 * ssaoFastAcos(x) * sinG - cos2) / 4.0;
}

#ifndef SSAO_BITMASK
// The union of two bands of hidden directions (top, bottom cosines) when they overlap, else
// the wider; an empty band is (low, low).
vec2 ssaoMergeBand(vec2 band, vec2 chain, float low)
{
  if (band.x <= low)
  {
    return chain;
  }
  bool overlap = chain.y <= band.x && chain.x >= band.y;
  return overlap ? vec2(max(band.x, chain.x), min(band.y, chain.y))
                 : (chain.x - chain.y > band.x - band.y ? chain : band);
}

// One side of a slice's horizon search, as cosines of angles from v: x the highest horizon
// within R of the samples taken as height field (shells, and solids with their slabs),
// starting at `low`, the tangent plane's; y and z the top and the bottom of the band of
// directions hidden by the thin solids' samples (walls thinner than the slab), `low` for both
// when there is none.
//
// Thin solids: a solid whose walls are thinner than the slab T does not extend behind its
// visible surface, so it hides only the directions between its samples within R that lie on
// one surface (consecutive samples joined by the slope rule, ssaoSurfaceSlope), the chain;
// the directions below the chain reach farther than R or pass beneath the wall. A chain
// that joins P's own surface (a fin standing on the floor P lies on) reaches the tangent
// plane and is a height field again. Where several chains are found, the band keeps their
// union when they overlap, else the widest (one band per side; the pass has no per-side
// list).
vec3 ssaoHorizonSide(vec2 c, vec2 dir, float exitDistance, vec2 alpha, vec2 beta, vec2 dAlpha,
  vec2 dBeta, vec3 pb, vec3 v, vec2 gradient, float low, float screenRadius, float stepJitter)
{
  // binary visibility within R, softened between SSAO_FALLOFF_INNER R and
  // SSAO_FALLOFF_OUTER R (on the squared distance), so that on average it cuts at R;
  // background is infinitely far
  const float outer2 = SSAO_FALLOFF_OUTER * SSAO_FALLOFF_OUTER;
  const float inner2 = SSAO_FALLOFF_INNER * SSAO_FALLOFF_INNER;
  float hi = outer2 * radius * radius;
  float invRange = 1.0 / ((outer2 - inner2) * radius * radius);
  // solid slabs: the sphere where the falloff starts, (SSAO_FALLOFF_INNER R)^2, and its
  // inverse radius
  float lo = inner2 * radius * radius;
  float invLo = 1.0 / (SSAO_FALLOFF_INNER * radius);
  float horizon = low;
  // the thin solids' band, and the chain being followed: its top and bottom, and the
  // previous sample (P at first, on the tangent plane) with its cosine
  vec2 band = vec2(low);
  vec2 chain = vec2(low);
  bool inChain = false;
  vec3 previousQ = pb;
  float previousCosine = low;
#ifdef SSAO_BACK_FACES
  // the measured slabs' chords: the highest entry and the lowest end (empty: low, 1)
  vec2 chords = vec2(low, 1.0);
#endif
  for (int step = 0; step < SSAO_STEPS; ++step)
  {
    vec3 q;
    ivec2 texel;
    float texelZ;
    float solidDepth;
    bool valid = ssaoSliceSample(step, c, dir, exitDistance, alpha, beta, dAlpha, dBeta,
      gradient, screenRadius, stepJitter, q, texel, texelZ, solidDepth);
    vec3 delta = q - pb;
    float d2 = dot(delta, delta);
    float weight = clamp((hi - d2) * invRange, 0.0, 1.0);
    // a solid thinner than a texel's footprint (pins, wires) is drawn only where it covers
    // the texel's centre, so the texel overstates it: it occludes by the fraction it covers
#ifdef SSAO_SOLIDS
    float footprint = 2.0 * (projMatrix[2][3] * q.z + projMatrix[3][3]) /
      (float(size.x) * projMatrix[0][0]);
    weight *= solidDepth > 0.0 ? min(solidDepth / max(footprint, 1e-30), 1.0) : 1.0;
#endif
    float cosine = dot(delta, v) * inversesqrt(max(d2, 1e-30));
    float h = valid && weight > 0.0 ? max(mix(low, cosine, weight), low) : low;
    bool chord = false;
    vec2 chordSeg = vec2(low);
#ifdef SSAO_SLABS
    if (valid && weight < 1.0 && thickness > 0.0 && solidDepth > 0.0)
    {
      // |delta + s e|^2 = (SSAO_FALLOFF_INNER R)^2: s = -b -+ sqrt(b^2 - d2 + lo), b = delta . e; the first
      // root, when it lies on the slab (0 <= s <= T), is its entry into the sphere
      vec3 e = ssaoParallel() ? vec3(0.0, 0.0, -1.0) : q * inversesqrt(dot(q, q));
      float b = dot(delta, e);
      float disc = b * b - d2 + lo;
      float s0 = -b - sqrt(max(disc, 0.0));
#ifdef SSAO_BACK_LAYER
      // the slab ends at the surface behind: its view-z depth, along the eye ray (e.z < 0)
      float depth = max(texelZ - texelFetch(backZTex, texel, 0).r, 0.0);
      float slab = min(thickness, depth / max(-e.z, 1e-6));
#else
      // a solid thinner than the slab gets none: behind a wall thinner than T the space is
      // open, and the slab's entry would make the horizon count it as blocked (a heat sink's
      // fins, a shell of closed boxes)
      float slab = solidDepth >= thickness ? thickness : 0.0;
#ifdef SSAO_BACK_FACES
      // measured: the slab ends at the solid's hidden side, along the eye ray (e.z < 0),
      // capped at SSAO_MEASURED_SLAB_CAP R; not measured, it keeps the assumed depth
      vec2 hiddenSide = texelFetch(backFacesTex, texel, 0).rg;
      float hidden = -hiddenSide.x;
      bool measured = slab > 0.0 && hidden < 0.5 * SSAO_NO_HIDDEN_SIDE;
      if (measured)
      {
        slab = min(SSAO_MEASURED_SLAB_CAP * radius, max(hidden + texelZ, 0.0) / max(-e.z, 1e-6));
      }
#endif
#endif
      if (disc >= 0.0 && s0 >= 0.0 && s0 <= slab)
      {
#ifdef SSAO_BACK_FACES
        // s1: where the eye ray leaves the sphere. A measured hidden side before it ends the
        // solid within R: a chord, with open space behind (unless the solid's pieces may
        // overlap, hiddenSide.y < 0); else the slab raises the horizon to its entry
        float s1 = -b + sqrt(max(disc, 0.0));
        if (measured && hiddenSide.y > 0.0 && slab < s1)
        {
          vec3 endQ = delta + slab * e;
          vec2 seg = vec2(dot(delta + s0 * e, v) * invLo,
            dot(endQ, v) * inversesqrt(max(dot(endQ, endQ), 1e-30)));
          chordSeg = max(vec2(max(seg.x, seg.y), min(seg.x, seg.y)), vec2(low));
          chord = true;
        }
        else
#endif
        h = max(h, dot(delta + s0 * e, v) * invLo);
      }
    }
#endif
    valid = valid && (weight > 0.0 || h > low);
#ifdef SSAO_THIN_SOLIDS
    bool thin = valid && thickness > 0.0 && solidDepth > 0.0 && solidDepth < thickness;
#else
    bool thin = false;
#endif
#ifdef SSAO_BACK_FACES
    chords = chord ? vec2(max(chords.x, chordSeg.x), min(chords.y, chordSeg.y)) : chords;
#endif
    if (thin)
    {
      // joined to the previous sample (any kind, or P) when on one surface with it
      vec3 step3 = q - previousQ;
      float dz2 = step3.z * step3.z;
      float lateral2 = max(dot(step3, step3) - dz2, 0.0);
      bool joined =
        dz2 < solidDepth * solidDepth + ssaoSurfaceSlope * ssaoSurfaceSlope * lateral2;
      if (!inChain)
      {
        chain = vec2(h, joined ? min(h, previousCosine) : h);
      }
      else if (joined)
      {
        chain = vec2(max(chain.x, h), min(chain.y, h));
      }
      else
      {
        band = ssaoMergeBand(band, chain, low);
        chain = vec2(h);
      }
      inChain = true;
    }
    else
    {
      if (inChain)
      {
        band = ssaoMergeBand(band, chain, low);
        inChain = false;
      }
      horizon = h >= horizon ? h : mix(horizon, h, valid ? thinOccluderCompensation : 0.0);
    }
    previousQ = valid ? q : ssaoNoSample;
    previousCosine = h;
  }
  if (inChain)
  {
    band = ssaoMergeBand(band, chain, low);
  }
#ifdef SSAO_BACK_FACES
  if (chords.x > low)
  {
    band = ssaoMergeBand(band, chords, low);
  }
#endif
  return vec3(horizon, band);
}
#else
// Visibility bitmask (O. Therrien, Y. Levesque, G. Gilet, "Screen Space Indirect Lighting
// with Visibility Bitmask", The Visual Computer 39, 2023): each sample is a surface of
// thickness T along its eye ray, which hides the directions between its front point q and its
// back point q + T e (e pointing away from the eye) and no others, so an occluder does not
// extend infinitely far behind itself. One side of a slice, the angles a from v in
// [0, pi/2 + g] (g = +-gamma, the normal's angle towards this side), is divided into 32
// sectors of equal cosine-weighted measure (not of equal angle, as in the paper): the sector
// of a is the cumulative measure
//   A(a) = integral_0^a sin(x) cos(x - g) dx = (cos g + 2 a sin g - cos(2 a - g)) / 4
// (eq. 10 of the GTAO paper) over the side's total A(pi/2 + g) = (2 cos g + (pi + 2 g) sin g)
// / 4. The side's visibility is its total times the fraction of sectors no sample hid; with
// T infinite it is the horizon method's arc (to within a sector).


// Bits [i0, i1) of a 32-bit mask, 0 <= i0, i1 <= 32 (empty if i1 <= i0).
uint ssaoSectorBits(int i0, int i1)
{
  uint below1 = i1 >= 32 ? 0xFFFFFFFFu : (1u << uint(i1)) - 1u;
  uint below0 = i0 >= 32 ? 0xFFFFFFFFu : (1u << uint(i0)) - 1u;
  return below1 & ~below0;
}

// Number of set bits (GLSL 1.50 has no bitCount).
int ssaoBitCount(uint m)
{
  m = m - ((m >> 1u) & 0x55555555u);
  m = (m & 0x33333333u) + ((m >> 2u) & 0x33333333u);
  m = (m + (m >> 4u)) & 0x0F0F0F0Fu;
  return int((m * 0x01010101u) >> 24u);
}

// One side of a slice: its cosine-weighted visible measure, in [0, A(pi/2 + g)]; cosG and
// sinG are g's cosine and sine.
float ssaoBitmaskSide(vec2 c, vec2 dir, float exitDistance, vec2 alpha, vec2 beta, vec2 dAlpha,
  vec2 dBeta, vec3 pb, vec3 v, vec2 gradient, float g, float cosG, float sinG, float screenRadius,
  float stepJitter)
{
  float total = (2.0 * cosG + (SSAO_PI + 2.0 * g) * sinG) / 4.0;
  float toSector = 32.0 / max(total, 1e-30);
  float r2 = radius * radius;
  uint hidden = 0u;
  // the previous sample's front sector and position, when within R (else one no sample can
  // connect to)
  float previousSector = 0.0;
  vec3 previousQ = ssaoNoSample;
  for (int step = 0; step < SSAO_STEPS; ++step)
  {
    vec3 q;
    ivec2 texel;
    float texelZ;
    float solidDepth;
    bool valid = ssaoSliceSample(step, c, dir, exitDistance, alpha, beta, dAlpha, dBeta,
      gradient, screenRadius, stepJitter, q, texel, texelZ, solidDepth);
    vec3 front = q - pb;
    float d2 = dot(front, front);
    // binary visibility within R (of the front point); background is infinitely far
    if (valid && d2 < r2)
    {
      // away from the eye along q's eye ray: q / |q| (perspective, eye at the origin) or -z
      vec3 e = ssaoParallel() ? vec3(0.0, 0.0, -1.0) : q * inversesqrt(dot(q, q));
      vec3 back = front + thickness * e;
      float cosFront = dot(front, v) * inversesqrt(max(d2, 1e-30));
      float cosBack = dot(back, v) * inversesqrt(max(dot(back, back), 1e-30));
      // sectors rounded to the nearest boundary at both ends: partly hidden sectors count
      // half on average
      float s0 = clamp(ssaoSideMeasure(cosFront, cosG, sinG, g) * toSector, 0.0, 32.0);
      float s1 = clamp(ssaoSideMeasure(cosBack, cosG, sinG, g) * toSector, 0.0, 32.0);
      hidden |= ssaoSectorBits(int(s0 + 0.5), int(s1 + 0.5));
      // the surface between this sample and the previous one, when they are one surface
      // (ssaoSurfaceSlope), hides the directions between their fronts too: without it,
      // samples spread wider than the thickness would leave gaps in a continuous surface
      vec3 step3 = q - previousQ;
      float dz2 = step3.z * step3.z;
      float lateral2 = max(dot(step3, step3) - dz2, 0.0);
      if (dz2 < thickness * thickness + ssaoSurfaceSlope * ssaoSurfaceSlope * lateral2)
      {
        hidden |= ssaoSectorBits(
          int(min(s0, previousSector) + 0.5), int(max(s0, previousSector) + 0.5));
      }
      previousSector = s0;
      previousQ = q;
    }
    else
    {
      previousQ = ssaoNoSample;
    }
  }
  return total * float(32 - ssaoBitCount(hidden)) / 32.0;
}
#endif

#ifndef SSAO_BITMASK
// One side's visible measure from ssaoHorizonSide's (horizon, band top, band bottom): the
// directions above the horizon less those of a band that lies wholly above it; a band that
// reaches the horizon only raises it. Starting at the tangent plane and taking maxima keeps
// gamma - pi/2 <= h0 <= 0 <= h1 <= gamma + pi/2. cosG, sinG and g as in ssaoSideMeasure.
float ssaoSideVisibility(vec3 side, float cosG, float sinG, float g)
{
  if (side.z <= side.x)
  {
    return ssaoSideMeasure(max(side.x, side.y), cosG, sinG, g);
  }
  return ssaoSideMeasure(side.y, cosG, sinG, g) + ssaoSideMeasure(side.x, cosG, sinG, g) -
    ssaoSideMeasure(side.z, cosG, sinG, g);
}
#endif

void main()
{
  ivec2 aoPix;
  ivec2 pix;
  vec3 p;
  vec3 n;
  if (!ssaoFragmentShadingPoint(aoPix, pix, p, n))
  {
    gl_FragData[0] = vec4(-1.0); // background: no samples, left out of the denoiser
    return;
  }
  vec3 v = ssaoViewDirection(p);
  // samples are lowered by the bias along n, so that P's own surface (rounding puts its
  // samples a hair above or below the tangent plane) does not occlude it
  vec3 pb = p + bias * n;

  // R projected at P's depth, in pixels (clip w is -z in perspective, 1 in parallel)
  float w = projMatrix[2][3] * p.z + projMatrix[3][3];
  float screenRadius = min(radius * 0.5 * float(size.x) * projMatrix[0][0] / w, maxScreenRadius);
  if (screenRadius < 1.0)
  {
    ssaoWriteAO(aoPix, 1.0); // R within one pixel: nothing to find
    return;
  }

  // ssaoViewPosition(s, z) = (z alpha(s) + beta(s), z), alpha and beta affine in s
  vec2 c = vec2(pix) + 0.5;
  vec2 diag = vec2(projMatrix[0][0], projMatrix[1][1]);
  vec2 ndc = 2.0 * c / vec2(size) - 1.0;
  vec2 alpha = (ndc * projMatrix[2][3] - vec2(projMatrix[2][0], projMatrix[2][1])) / diag;
  vec2 beta = (ndc * projMatrix[3][3] - vec2(projMatrix[3][0], projMatrix[3][1])) / diag;
  vec2 gradient = 2.0 / (vec2(size) * diag); // d ndc / d pixel, divided by the diagonal

  // P's tangent plane in screen space (edge-on, den <= 0 drops the samples)
  vec2 planeGradient = ssaoPlaneGradient(n, p);
  // per-pixel rotation of the slices and jitter of the steps, from the noise tile's angle,
  // shifted every frame by frameJitter (zero unless the view is still)
  vec2 rot = texelFetch(noiseTex, aoPix & (SSAO_NOISE_SIZE - 1), 0).rg;
  float u = fract(atan(rot.y, rot.x) / (2.0 * SSAO_PI) + 1.0);
  float sliceJitter = fract(u + frameJitter.x);
  float stepJitter = fract(u * float(SSAO_NOISE_SIZE) + 0.5 + frameJitter.y);

  float visibility = 0.0;
  for (int slice = 0; slice < SSAO_SLICES; ++slice)
  {
    float phi = (float(slice) + sliceJitter) * SSAO_PI / float(SSAO_SLICES);
    vec2 dir = vec2(cos(phi), sin(phi)); // screen direction; view x and y point the same way

    // the slice plane holds v and the view direction of dir; n projected into it
    vec3 directionVec = vec3(dir, 0.0);
    vec3 orthoDirectionVec = directionVec - dot(directionVec, v) * v;
    vec3 axisVec = normalize(cross(orthoDirectionVec, v));
    vec3 projectedNormal = n - axisVec * dot(n, axisVec);
    float projectedLength = length(projectedNormal);
    float cosGamma = clamp(dot(projectedNormal, v) / max(projectedLength, 1e-20), 0.0, 1.0);
    float side = dot(orthoDirectionVec, projectedNormal) >= 0.0 ? 1.0 : -1.0;
    float gamma = side * ssaoFastAcos(cosGamma);
    float sinGamma = side * sqrt(1.0 - cosGamma * cosGamma);

    vec2 dAlpha = gradient * projMatrix[2][3] * dir;
    vec2 dBeta = gradient * projMatrix[3][3] * dir;
#ifdef SSAO_BITMASK
    visibility += projectedLength *
      (ssaoBitmaskSide(c, dir, ssaoExitDistance(c, dir), alpha, beta, dAlpha, dBeta, pb, v,
         planeGradient, gamma, cosGamma, sinGamma, screenRadius, stepJitter) +
        ssaoBitmaskSide(c, -dir, ssaoExitDistance(c, -dir), alpha, beta, -dAlpha, -dBeta, pb, v,
          planeGradient, -gamma, cosGamma, -sinGamma, screenRadius, stepJitter));
#else
    // horizons start at the tangent plane: h = gamma + pi/2 on the +dir side (cos h =
    // -sin gamma), gamma - pi/2 on the other (cos h = sin gamma)
    vec3 side1 = ssaoHorizonSide(c, dir, ssaoExitDistance(c, dir), alpha, beta, dAlpha, dBeta,
      pb, v, planeGradient, -sinGamma, screenRadius, stepJitter);
    vec3 side0 = ssaoHorizonSide(c, -dir, ssaoExitDistance(c, -dir), alpha, beta, -dAlpha,
      -dBeta, pb, v, planeGradient, sinGamma, screenRadius, stepJitter);
    visibility += projectedLength *
      (ssaoSideVisibility(side0, cosGamma, -sinGamma, -gamma) +
        ssaoSideVisibility(side1, cosGamma, sinGamma, gamma));
#endif
  }

  // Not clamped to 1 here: with few slices a pixel's estimate scatters around the true value
  // (the slice through a tilted normal alone gives up to 1.4 on an open plane), and the blur
  // over the noise tile must average the scatter, not its clipped part. The composite clamps.
  float ao = max(visibility / float(SSAO_SLICES), 0.0);
  ssaoWriteAO(aoPix, ao);
}
