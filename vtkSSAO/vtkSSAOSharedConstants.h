// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAOSharedConstants.h: the constants that the pass's C++ code and its shaders both use,
// defined once. Plain preprocessor definitions, valid C++ and GLSL: the C++ sources include
// this file, and the build encodes it into the shader string vtkSSAOSharedConstantsGLSL that
// vtkSSAOCommonLib.glsl (the //VTK::SSAO::Common tag) carries into every shader.
#ifndef vtkSSAOSharedConstants_h
#define vtkSSAOSharedConstants_h

// pi, for the shaders (the C++ code has vtkMath::Pi()).
#define SSAO_PI 3.14159265358979

// The R2 low-discrepancy sequence (M. Roberts, "The Unreasonable Effectiveness of
// Quasirandom Sequences", 2018): element j is (fract(j A1), fract(j A2)), A1 = 1/g and
// A2 = 1/g^2 with g the plastic number. Progressive refinement's frame jitter and the ray
// tracer's directions.
#define SSAO_R2_A1 0.7548776662466927
#define SSAO_R2_A2 0.5698402909980532

// The horizon search's binary visibility within R, softened linearly on the squared distance
// between SSAO_FALLOFF_INNER R and SSAO_FALLOFF_OUTER R, so that on average it cuts at R.
#define SSAO_FALLOFF_INNER 0.975
#define SSAO_FALLOFF_OUTER 1.025

// Side of the square rotation-noise tile (pixels). The denoiser covers exactly one tile, and
// the shaders wrap pixel coordinates into it with a bit mask: a power of two.
#define SSAO_NOISE_SIZE 4

// Larger than any distance, depth or squared distance of a scene, still a finite float
// (whose largest is 3.4e38): the sentinels below and the shaders' "none found yet".
#define SSAO_HUGE 3.0e38

// What the normal target is cleared to: no polydata mapper wrote the pixel. Both components;
// outside [-1, 1]^2, so no encoded unit normal is ever equal to it.
#define SSAO_NO_GBUFFER 8.0

// What the view-z target is cleared to: infinitely far (background never occludes).
#define SSAO_FAR_VIEW_Z (-SSAO_HUGE)

// What the second depth layer's view z is cleared to where nothing lies behind the visible
// surface: in front of the eye, which the AO shader reads as no depth of solid.
#define SSAO_NOTHING_BEHIND SSAO_HUGE

// BackFaceDepth: what the hidden sides' view-z target is cleared to (its negative) where no
// fragment of a solid's hidden side was drawn: a distance farther than anything, which the AO
// shader reads as not measured (the slab keeps its assumed depth).
// A measured slab is capped at SSAO_MEASURED_SLAB_CAP x R.
#define SSAO_NO_HIDDEN_SIDE SSAO_HUGE
#define SSAO_MEASURED_SLAB_CAP 2.0
// vtkSSAOSurfaceClassifier: a solid's pieces overlap when more than one in this many of its
// thickness rays meets a side that faces against the ray (rounding at grazing hits stays
// below it)
#define SSAO_OVERLAPPING_HITS_DIVISOR 100

// Depth of solid (view units, the view-z target's second channel) written for a solid whose
// wall thickness is not estimated (SolidDetection off, or the SOLID() key): the slabs are
// then HorizonThickness x R deep. A shell writes 0.
#define SSAO_UNLIMITED_SOLID_DEPTH 1.0e30

// AdaptiveResolution: the quarter-resolution AO grid is used when R projects to at least this
// many of its pixels (4 viewport pixels each) at the depth of the scene's centre, and left
// again below SSAO_RESOLUTION_HYSTERESIS times as many. AO varies over distances of the order
// of R (its gradient is bounded by about 1/R away from creases and contacts), so the error of
// interpolating it from a lattice grows with the lattice spacing relative to R: this keeps
// the spacing at or below 1/SSAO_AO_PIXELS_PER_RADIUS of R (docs/findings.md, "Adaptive
// resolution", measures the error against the spacing).
#define SSAO_AO_PIXELS_PER_RADIUS 32.0
#define SSAO_RESOLUTION_HYSTERESIS 0.8

// vtkSSAORenderPass::Quality: one row per level (Low, Medium, High, Ultra) of horizon slices,
// horizon steps per slice side, hemisphere kernel samples, viewport pixels per AO pixel along
// each axis (1 or 2), and whether the 4x4 grid replaces the 2x2 one where R covers at least
// SSAO_AO_PIXELS_PER_RADIUS of its pixels (1) or not (0). Medium is the default.
#define SSAO_QUALITY_LEVEL_COUNT 4
#define SSAO_QUALITY_LEVELS                                                                        \
  {                                                                                                \
    { 2, 8, 8, 2, 1 }, { 2, 16, 16, 2, 1 }, { 2, 32, 32, 2, 0 },                                   \
    {                                                                                              \
      4, 32, 64, 1, 0                                                                              \
    }                                                                                              \
  }

// Tangent-plane distance, as a fraction of R, at which the bilateral denoiser's and the
// upsampling's depth weight reaches zero (vtkSSAODenoiseLib.glsl, tau).
#define SSAO_DENOISE_TOLERANCE 0.1

// The depth test's resolution at the far plane, as a fraction of the depth range, above
// which the G-buffer draw orders the faces of solids itself: a back face yields to a front
// face up to SSAO_FRONT_FACE_STEPS steps of the float depth (2^-24) behind it. Walls thinner
// than the resolution otherwise fight in the depth test, and a pixel that shows the wall's
// back face reads as a pit that occludes it (TestSSAORenderPassHardCases, near/far 1e-6).
// VTK's usual clipping ranges (near/far 1e-3, a resolution of 6e-5) stay below it.
#define SSAO_COARSE_DEPTH 1.0e-4
#define SSAO_FRONT_FACE_STEPS 4.0

// Ray-traced refinement: the depth of the traversal stack of the bounding-volume hierarchy
// (vtkSSAOTraceLib.glsl). The builder stops splitting at SSAO_TRACE_STACK - 1 levels, so a
// traversal, which pushes at most one node per level, never overflows it.
#define SSAO_TRACE_STACK 48

// Ray-traced refinement: at most this many triangles per leaf of the hierarchy.
#define SSAO_TRACE_LEAF_SIZE 4

// Ray-traced refinement: the triangles and the hierarchy are 2D textures of this many texels
// per row (texel i at (i mod width, i / width)): textures, unlike buffer objects, are released
// by the window with its context (an OSMesa window makes a new one on every resize), so the
// pass never deletes a name in a context that did not make it. A power of two, 2^12.
#define SSAO_TRACE_TEXTURE_WIDTH_LOG2 12

#endif
