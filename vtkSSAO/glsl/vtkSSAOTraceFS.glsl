//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO, ray-traced refinement, every still frame: more visibility rays for every valid
// pixel. AO(p) = 1/pi * integral over the hemisphere of V_R(p, w) cos(theta) dw, V_R = 1 when
// no triangle lies within R of p along w (binary, either face): the reference's definition,
// estimated as it is, by the fraction of unoccluded cosine-distributed rays (Malley's
// method). The directions of pixel i follow Roberts' R2 sequence ("The Unreasonable
// Effectiveness of Quasirandom Sequences", 2018), progressive over the frames, with a
// Cranley-Patterson rotation per pixel from a hash of its index, so that neighbours' errors
// are independent. Adds (v, v^2) to the running sums (additive blending), v the unoccluded
// fraction of this frame's rays: the mean is sum / frames, the spread of the frames' values
// gives the error estimate.
//=========================================================================

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Settings

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Trace

uniform sampler2D originTex;  // the primary hits (vtkSSAOTracePrimaryFS.glsl)
uniform sampler2D hitNormalTex;
uniform vec2 sequenceStart;   // fract(a (j + 1)) of this frame's first ray j, a = (1/g, 1/g^2)
uniform int raysPerFrame;
uniform float radius;
uniform float rayOffset;      // start of the rays off the surface, along the normal

const vec2 ssaoR2 = vec2(SSAO_R2_A1, SSAO_R2_A2);

// Wellons' "lowbias32" integer hash.
uint ssaoHash(uint x)
{
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

// Orthonormal basis around unit n (Duff et al., "Building an Orthonormal Basis, Revisited",
// JCGT 6(1), 2017).
void ssaoBasis(vec3 n, out vec3 t, out vec3 b)
{
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float c = n.x * n.y * a;
  t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
  b = vec3(c, s + n.y * n.y * a, -n.y);
}

void main()
{
  ivec2 pix = ivec2(texCoord * vec2(size));
  vec4 origin = texelFetch(originTex, pix, 0);
  if (origin.w < 0.5)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  vec3 n = texelFetch(hitNormalTex, pix, 0).xyz;
  vec3 t;
  vec3 b;
  ssaoBasis(n, t, b);
  vec3 o = origin.xyz + rayOffset * n;
  // (the seed differs from the reference's, whose estimate this one is compared to)
  uint h = ssaoHash(uint(pix.y * size.x + pix.x) ^ 0x5bd1e995u);
  vec2 rotation = vec2(float(h & 0xffffu), float(h >> 16u)) / 65536.0;
  int open = 0;
  for (int i = 0; i < raysPerFrame; ++i)
  {
    vec2 u = fract(rotation + sequenceStart + ssaoR2 * float(i));
    float r = sqrt(u.x);
    float phi = 2.0 * SSAO_PI * u.y;
    vec3 d = r * cos(phi) * t + r * sin(phi) * b + sqrt(max(0.0, 1.0 - u.x)) * n;
    int hit;
    open += ssaoTrace(o, d, radius, false, hit) < 0.0 ? 1 : 0;
  }
  float v = float(open) / float(raysPerFrame);
  gl_FragData[0] = vec4(v, v * v, 0.0, 0.0);
}
