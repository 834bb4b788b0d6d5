// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to CrowdPoseJob.cxx, included once per instruction set inside its own namespace, after
// L (characters at once) and Lane (a vector of L doubles) and with ARMATURE_LANES_TARGET (the
// target attribute), ARMATURE_LANES (inline, always inlined, the target) and
// ARMATURE_LANES_WIDTH (128, 256 or 512: the square root's instruction) defined: the lanes'
// sampling, TRS, FK and palette, each function compiled for that target, and PoseRange. No include
// guard on purpose.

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
    // glTF 2.0 Appendix C, as SampleTrack writes it.
    const Lane u2 = u * u;
    const Lane u3 = u2 * u;
    const Lane h00 = 2 * u3 - 3 * u2 + 1;
    const Lane h10 = u3 - 2 * u2 + u;
    const Lane h01 = -2 * u3 + 3 * u2;
    const Lane h11 = u3 - u2;
    for (int c = 0; c < C; ++c)
    {
      Lane v0;
      Lane m0;
      Lane v1;
      Lane m1;
      for (int l = 0; l < L; ++l)
      {
        v0[l] = first[l][C + c];
        m0[l] = first[l][2 * C + c];
        v1[l] = second[l][C + c];
        m1[l] = second[l][c];
      }
      out[c] = h00 * v0 + h10 * dt * m0 + h01 * v1 + h11 * dt * m1;
    }
  }
  else
  {
    Lane a[C];
    Lane b[C];
    for (int c = 0; c < C; ++c)
    {
      for (int l = 0; l < L; ++l)
      {
        a[c][l] = first[l][c];
        b[c][l] = second[l][c];
      }
    }
    if (track.IsRotation)
    {
      // Shortest-path slerp (slerp::Weights).
      Lane d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
      for (int c = 0; c < C; ++c)
      {
        b[c] = d < 0.0 ? -b[c] : b[c];
      }
      d = d < 0.0 ? -d : d;
      d = d > 1.0 ? Splat(1.0) : d; // std::min(d, 1.0)
      Lane wa;
      Lane wb;
      slerp::Weights(d, Sqrt((1.0 - d) * 0.5), u, wa, wb);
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
  if (track.IsRotation)
  {
    const Lane squared = out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3];
    const Lane len = Sqrt(squared);
    for (int c = 0; c < C; ++c)
    {
      out[c] /= len;
    }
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
      const AnimationChannel* channels = clip->Channels.data();
      if (a->Channel[0] >= 0)
      {
        SampleLanes<3>(channels[a->Channel[0]].View(), times, t);
      }
      else
      {
        t[0] = Splat(a->T.x);
        t[1] = Splat(a->T.y);
        t[2] = Splat(a->T.z);
      }
      if (a->Channel[1] >= 0)
      {
        SampleLanes<4>(channels[a->Channel[1]].View(), times, q);
      }
      else
      {
        q[0] = Splat(a->R.x);
        q[1] = Splat(a->R.y);
        q[2] = Splat(a->R.z);
        q[3] = Splat(a->R.w);
      }
      if (a->Channel[2] >= 0)
      {
        SampleLanes<3>(channels[a->Channel[2]].View(), times, s);
      }
      else
      {
        s[0] = Splat(a->S.x);
        s[1] = Splat(a->S.y);
        s[2] = Splat(a->S.z);
      }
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

// Characters [begin, end), L at a time; scratch: #J Lanes34.
ARMATURE_LANES_TARGET void PoseRange(const CrowdPoseJob& job,
  std::size_t begin,
  std::size_t end,
  double* scratch)
{
  auto* world = reinterpret_cast<Lanes34*>(scratch);
  for (std::size_t b = begin; b < end; b += L)
  {
    PoseLanes(job, b, std::min<std::size_t>(L, end - b), world);
  }
}
