// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to CrowdPoseJob.cxx, included once per instruction set inside its own namespace with
// ARMATURE_LANES_TARGET (the target attribute) and ARMATURE_LANES_WIDTH (128, 256 or 512: the
// register's bits) defined, which it undefines: the lanes' sampling, TRS, FK and palette for L
// characters at once, each function compiled for that target, and PoseRange. No include guard
// on purpose.

#define ARMATURE_LANES ARMATURE_ALWAYS_INLINE ARMATURE_LANES_TARGET

inline constexpr int L = ARMATURE_LANES_WIDTH / 64; // characters at once

// L doubles, one per character, operated on element by element (aligned to their size).
typedef double Lane __attribute__((vector_size(L * sizeof(double))));

// 3x4 affine matrices of L characters: row-major entry k (as in Affine34) in m[k].
struct Lanes34
{
  Lane m[12];
};
static_assert(sizeof(Lanes34) == 12 * L * sizeof(double), "Lanes34 is packed doubles");

ARMATURE_LANES Lane Splat(double x)
{
  return Lane{} + x;
}

// The correctly rounded square roots of a Lane: one instruction per register where the
// target has one.
ARMATURE_LANES Lane Sqrt(const Lane& x)
{
#if ARMATURE_LANES_WIDTH == 512
  __m512d v;
  std::memcpy(&v, &x, sizeof(v));
  v = _mm512_sqrt_pd(v);
#elif ARMATURE_LANES_WIDTH == 256
  __m256d v;
  std::memcpy(&v, &x, sizeof(v));
  v = _mm256_sqrt_pd(v);
#elif ARMATURE_SKINNING_X86
  __m128d v;
  std::memcpy(&v, &x, sizeof(v));
  v = _mm_sqrt_pd(v);
#else
  double v[L];
  for (int l = 0; l < L; ++l)
  {
    v[l] = std::sqrt(x[l]);
  }
#endif
  Lane r;
  std::memcpy(&r, &v, sizeof(r));
  return r;
}

// A C-component track at each lane's time: SampleTrack's arithmetic on L lanes. The key pair
// of each lane is found one lane at a time; holds (before the first key, after the last, one
// key) and Step read key i twice with u = 0 (and dt = 0), which gives key i's values exactly.
template <int C>
ARMATURE_LANES void SampleLanes(const TrackView& track, const double* times, Lane* out)
{
  const std::size_t k = track.Times.size();
  const bool cubic = track.Mode == Interpolation::CubicSpline;
  const std::size_t perKey = static_cast<std::size_t>(C) * (cubic ? 3 : 1);
  const double* keys = track.Times.data();
  const double* values = track.Values.data();
  const double* first[L];  // key i's entries (cubic: in-tangent, value, out-tangent)
  const double* second[L]; // key i + 1's
  Lane u = {};
  Lane dt = {};
  for (int l = 0; l < L; ++l)
  {
    const double t = times[l];
    std::size_t i0 = 0;
    std::size_t i1 = 0;
    if (k == 1 || !(t > keys[0]))
    {
    }
    else if (t >= keys[k - 1])
    {
      i0 = i1 = k - 1;
    }
    else
    {
      const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(keys, keys + k, t) - keys) - 1;
      i0 = i1 = i;
      if (track.Mode != Interpolation::Step)
      {
        i1 = i + 1;
        dt[l] = keys[i + 1] - keys[i];
        u[l] = (t - keys[i]) / dt[l];
      }
    }
    first[l] = values + i0 * perKey;
    second[l] = values + i1 * perKey;
  }
  if (cubic)
  {
    // glTF 2.0 Appendix C (track::Hermite, as SampleTrack).
    for (int c = 0; c < C; ++c)
    {
      Lane v0 = {};
      Lane m0 = {};
      Lane v1 = {};
      Lane m1 = {};
      for (int l = 0; l < L; ++l)
      {
        v0[l] = first[l][C + c];
        m0[l] = first[l][2 * C + c];
        v1[l] = second[l][C + c];
        m1[l] = second[l][c];
      }
      track::Hermite(u, dt, v0, m0, v1, m1, out[c]);
    }
  }
  else
  {
    Lane a[C] = {};
    Lane b[C] = {};
    for (int c = 0; c < C; ++c)
    {
      for (int l = 0; l < L; ++l)
      {
        a[c][l] = first[l][c];
        b[c][l] = second[l][c];
      }
    }
    // Rotations (C = 4, IsRotation): shortest-path slerp (track::SlerpWeights); else lerp.
    const bool rotation = C == 4 && track.IsRotation;
    if (rotation)
    {
      Lane d = a[0] * b[0];
      for (int c = 1; c < C; ++c)
      {
        d = d + a[c] * b[c];
      }
      for (int c = 0; c < C; ++c)
      {
        b[c] = d < 0.0 ? -b[c] : b[c];
      }
      d = d < 0.0 ? -d : d;
      d = d > 1.0 ? Splat(1.0) : d; // std::min(d, 1.0)
      Lane wa;
      Lane wb;
      track::SlerpWeights(d, Sqrt((1.0 - d) * 0.5), u, wa, wb);
      for (int c = 0; c < C; ++c)
      {
        out[c] = wa * a[c] + wb * b[c];
      }
    }
    else
    {
      for (int c = 0; c < C; ++c)
      {
        out[c] = a[c] + u * (b[c] - a[c]);
      }
    }
  }
  if (C == 4 && track.IsRotation)
  {
    Lane squared = out[0] * out[0];
    for (int c = 1; c < C; ++c)
    {
      squared = squared + out[c] * out[c];
    }
    const Lane len = Sqrt(squared);
    for (int c = 0; c < C; ++c)
    {
      out[c] /= len;
    }
  }
}

// Channel `channel` of the clip at each lane's time (SampleLanes), or, for -1, the joint's rest
// value `rest` on every lane.
template <int C>
ARMATURE_LANES void SampleOrHold(const AnimationClip& clip,
  int channel,
  const double* times,
  const double* rest,
  Lane* out)
{
  if (channel >= 0)
  {
    SampleLanes<C>(clip.Channels[static_cast<std::size_t>(channel)].View(), times, out);
    return;
  }
  for (int c = 0; c < C; ++c)
  {
    out[c] = Splat(rest[c]);
  }
}

// T R S (ComposeTRS: GLM's mat3_cast, columns scaled) on L lanes; q is (x, y, z, w).
ARMATURE_LANES void ComposeLanes(const Lane* t, const Lane* q, const Lane* s, Lanes34& m)
{
  const Lane& x = q[0];
  const Lane& y = q[1];
  const Lane& z = q[2];
  const Lane& w = q[3];
  const Lane qxx = x * x;
  const Lane qyy = y * y;
  const Lane qzz = z * z;
  const Lane qxz = x * z;
  const Lane qxy = x * y;
  const Lane qyz = y * z;
  const Lane qwx = w * x;
  const Lane qwy = w * y;
  const Lane qwz = w * z;
  // Column c of the rotation is (rc0, rc1, rc2), as GLM indexes it.
  m.m[0] = (1.0 - 2.0 * (qyy + qzz)) * s[0];
  m.m[4] = (2.0 * (qxy + qwz)) * s[0];
  m.m[8] = (2.0 * (qxz - qwy)) * s[0];
  m.m[1] = (2.0 * (qxy - qwz)) * s[1];
  m.m[5] = (1.0 - 2.0 * (qxx + qzz)) * s[1];
  m.m[9] = (2.0 * (qyz + qwx)) * s[1];
  m.m[2] = (2.0 * (qxz + qwy)) * s[2];
  m.m[6] = (2.0 * (qyz - qwx)) * s[2];
  m.m[10] = (1.0 - 2.0 * (qxx + qyy)) * s[2];
  m.m[3] = t[0];
  m.m[7] = t[1];
  m.m[11] = t[2];
}

// r = a b for affine a, b in AffineMultiply's order: ((a_r0 b_0c + a_r1 b_1c) + a_r2 b_2c),
// plus a_r3 in column 3; b's entry (row, col) is B(b, 4 row + col): a Lane, or a double for
// every lane.
template <class B>
ARMATURE_LANES void MultiplyLanes(const Lanes34& a, const B& b, Lanes34& r)
{
  for (int row = 0; row < 3; ++row)
  {
    for (int col = 0; col < 4; ++col)
    {
      const Lane x =
        a.m[4 * row] * b[col] + a.m[4 * row + 1] * b[4 + col] + a.m[4 * row + 2] * b[8 + col];
      r.m[4 * row + col] = col == 3 ? x + a.m[4 * row + 3] : x;
    }
  }
}

// Characters [first, first + count) (count <= L; the other lanes repeat the first time and are
// not written), joint by joint in the skeleton's Order; world holds #J Lanes34.
ARMATURE_LANES void PoseLanes(const CrowdPoseJob& job,
  std::size_t first,
  std::size_t count,
  Lanes34* world)
{
  double times[L];
  for (std::size_t l = 0; l < static_cast<std::size_t>(L); ++l)
  {
    times[l] = job.Times[first + (l < count ? l : 0)];
  }
  const ClipSampler& sampler = *job.Sampler;
  const AnimationClip* clip = sampler.GetClip();
  const Skeleton& skeleton = *job.Skeleton;
  const std::size_t joints = skeleton.size();
  for (const int j : skeleton.Order)
  {
    Lanes34 local;
    const ClipSampler::JointTRS* a = sampler.Animation(static_cast<std::size_t>(j));
    if (!a)
    {
      const Affine34<double> rest =
        ToAffine34<double>(sampler.RestLocal(static_cast<std::size_t>(j)));
      for (int k = 0; k < 12; ++k)
      {
        local.m[k] = Splat(rest.m[k]);
      }
    }
    else
    {
      Lane t[3];
      Lane q[4];
      Lane s[3];
      const double translation[3] = { a->T.x, a->T.y, a->T.z };
      const double rotation[4] = { a->R.x, a->R.y, a->R.z, a->R.w };
      const double scale[3] = { a->S.x, a->S.y, a->S.z };
      SampleOrHold<3>(*clip, a->Channel[0], times, translation, t);
      SampleOrHold<4>(*clip, a->Channel[1], times, rotation, q);
      SampleOrHold<3>(*clip, a->Channel[2], times, scale, s);
      ComposeLanes(t, q, s, local);
    }
    Lanes34& w = world[j];
    const int p = skeleton.Parents[static_cast<std::size_t>(j)];
    if (p < 0)
    {
      w = local;
    }
    else
    {
      MultiplyLanes(world[p], local.m, w);
    }
    const Affine34<double> inverseBind =
      ToAffine34<double>(skeleton.InverseBind[static_cast<std::size_t>(j)]);
    Lanes34 palette;
    MultiplyLanes(w, inverseBind.m, palette);
    for (std::size_t l = 0; l < count; ++l)
    {
      Affine34<double>& out = job.Palettes[(first + l) * joints + static_cast<std::size_t>(j)];
      for (int k = 0; k < 12; ++k)
      {
        out.m[k] = palette.m[k][l];
      }
    }
    if (!job.Skinning.empty())
    {
      for (std::size_t l = 0; l < count; ++l)
      {
        Mat4& out = job.Skinning[(first + l) * joints + static_cast<std::size_t>(j)];
        for (int row = 0; row < 3; ++row)
        {
          for (int col = 0; col < 4; ++col)
          {
            out[col][row] = palette.m[4 * row + col][l];
          }
        }
        out[0][3] = out[1][3] = out[2][3] = 0.0;
        out[3][3] = 1.0;
      }
    }
  }
}

// Characters [begin, end), L at a time; scratch: #J Lanes34 from its first 64-byte boundary.
inline ARMATURE_LANES_TARGET void PoseRange(const CrowdPoseJob& job,
  std::size_t begin,
  std::size_t end,
  double* scratch)
{
  const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(scratch);
  auto* world = reinterpret_cast<Lanes34*>(scratch + ((64 - at % 64) % 64) / sizeof(double));
  for (std::size_t b = begin; b < end; b += L)
  {
    PoseLanes(job, b, std::min<std::size_t>(L, end - b), world);
  }
}

#undef ARMATURE_LANES
#undef ARMATURE_LANES_TARGET
#undef ARMATURE_LANES_WIDTH
