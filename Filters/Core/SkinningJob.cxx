#include "SkinningJob.h"

#include <cmath>
#include <sstream>

namespace armature
{

std::size_t ScalarSize(ScalarType t)
{
  switch (t)
  {
    case ScalarType::Int8:
    case ScalarType::UInt8:
      return 1;
    case ScalarType::Int16:
    case ScalarType::UInt16:
      return 2;
    case ScalarType::Int32:
    case ScalarType::UInt32:
    case ScalarType::Float32:
      return 4;
    default:
      return 8;
  }
}

namespace
{

bool IsInteger(ScalarType t)
{
  return t != ScalarType::Float32 && t != ScalarType::Float64;
}

bool IsReal(ScalarType t)
{
  return t == ScalarType::Float32 || t == ScalarType::Float64;
}

// Calls f(T{}) with the C++ type of t.
template <class F>
void WithType(ScalarType t, F&& f)
{
  switch (t)
  {
    case ScalarType::Int8:
      f(std::int8_t{});
      break;
    case ScalarType::UInt8:
      f(std::uint8_t{});
      break;
    case ScalarType::Int16:
      f(std::int16_t{});
      break;
    case ScalarType::UInt16:
      f(std::uint16_t{});
      break;
    case ScalarType::Int32:
      f(std::int32_t{});
      break;
    case ScalarType::UInt32:
      f(std::uint32_t{});
      break;
    case ScalarType::Int64:
      f(std::int64_t{});
      break;
    case ScalarType::UInt64:
      f(std::uint64_t{});
      break;
    case ScalarType::Float32:
      f(float{});
      break;
    case ScalarType::Float64:
      f(double{});
      break;
  }
}

template <class F>
void WithRealType(ScalarType t, F&& f)
{
  if (t == ScalarType::Float32)
  {
    f(float{});
  }
  else
  {
    f(double{});
  }
}

// Vertices are processed in chunks: all influence sets accumulate into a small blend buffer
// that stays in L1, then positions, normals and tangents stream through it. This keeps each
// inner loop free of type switches whatever mix of index/weight types the sets have.
constexpr std::size_t ChunkSize = 64;

template <class Real>
struct Chunk
{
  Affine34<Real> Blend[ChunkSize];
  Real WeightSum[ChunkSize];
};

template <class J, class W, class Real>
void Accumulate(const InfluenceSet& set, std::size_t first, std::size_t count,
  const Affine34<Real>* palette, std::size_t numberOfJoints, Chunk<Real>& chunk)
{
  const int c = set.Components;
  const J* joints = static_cast<const J*>(set.Joints) + first * c;
  const W* weights = static_cast<const W*>(set.Weights) + first * c;
  for (std::size_t v = 0; v < count; ++v)
  {
    Real* b = chunk.Blend[v].m;
    Real sum = 0;
    for (int k = 0; k < c; ++k)
    {
      const Real w = static_cast<Real>(weights[v * c + k]);
      const J j = joints[v * c + k];
      // Unsigned compare also rejects negative signed indices.
      if (w == Real(0) || static_cast<std::uint64_t>(j) >= numberOfJoints)
      {
        continue;
      }
      const Real* p = palette[static_cast<std::size_t>(j)].m;
      for (int i = 0; i < 12; ++i)
      {
        b[i] += w * p[i];
      }
      sum += w;
    }
    chunk.WeightSum[v] += sum;
  }
}

template <class Real>
std::size_t FinishBlend(std::size_t count, bool normalize, Chunk<Real>& chunk)
{
  std::size_t zero = 0;
  for (std::size_t v = 0; v < count; ++v)
  {
    Real* b = chunk.Blend[v].m;
    const Real sum = chunk.WeightSum[v];
    if (sum == Real(0))
    {
      // Rest position: identity.
      for (int i = 0; i < 12; ++i)
      {
        b[i] = (i == 0 || i == 5 || i == 10) ? Real(1) : Real(0);
      }
      ++zero;
    }
    else if (normalize && sum != Real(1))
    {
      const Real inv = Real(1) / sum;
      for (int i = 0; i < 12; ++i)
      {
        b[i] *= inv;
      }
    }
  }
  return zero;
}

template <class T, class Real>
void ApplyPoints(const VertexStream& s, std::size_t first, std::size_t count, const Chunk<Real>& chunk)
{
  const T* in = static_cast<const T*>(s.In) + 3 * first;
  T* out = static_cast<T*>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const Real* b = chunk.Blend[v].m;
    const Real x = static_cast<Real>(in[3 * v]);
    const Real y = static_cast<Real>(in[3 * v + 1]);
    const Real z = static_cast<Real>(in[3 * v + 2]);
    out[3 * v] = static_cast<T>(b[0] * x + b[1] * y + b[2] * z + b[3]);
    out[3 * v + 1] = static_cast<T>(b[4] * x + b[5] * y + b[6] * z + b[7]);
    out[3 * v + 2] = static_cast<T>(b[8] * x + b[9] * y + b[10] * z + b[11]);
  }
}

template <class Real>
inline void Normalize3(Real& x, Real& y, Real& z)
{
  const Real len2 = x * x + y * y + z * z;
  if (len2 > Real(0))
  {
    const Real inv = Real(1) / std::sqrt(len2);
    x *= inv;
    y *= inv;
    z *= inv;
  }
}

template <class T, class Real>
void ApplyNormals(const VertexStream& s, std::size_t first, std::size_t count, const Chunk<Real>& chunk)
{
  const T* in = static_cast<const T*>(s.In) + 3 * first;
  T* out = static_cast<T*>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const Real* b = chunk.Blend[v].m;
    // Columns of the linear part.
    const Real c0x = b[0], c0y = b[4], c0z = b[8];
    const Real c1x = b[1], c1y = b[5], c1z = b[9];
    const Real c2x = b[2], c2y = b[6], c2z = b[10];
    // Cofactor columns: c1 x c2, c2 x c0, c0 x c1.
    const Real ax = c1y * c2z - c1z * c2y, ay = c1z * c2x - c1x * c2z, az = c1x * c2y - c1y * c2x;
    const Real bx = c2y * c0z - c2z * c0y, by = c2z * c0x - c2x * c0z, bz = c2x * c0y - c2y * c0x;
    const Real cx = c0y * c1z - c0z * c1y, cy = c0z * c1x - c0x * c1z, cz = c0x * c1y - c0y * c1x;
    const Real det = c0x * ax + c0y * ay + c0z * az;
    const Real sign = det < Real(0) ? Real(-1) : Real(1);
    const Real x = static_cast<Real>(in[3 * v]);
    const Real y = static_cast<Real>(in[3 * v + 1]);
    const Real z = static_cast<Real>(in[3 * v + 2]);
    Real nx = sign * (ax * x + bx * y + cx * z);
    Real ny = sign * (ay * x + by * y + cy * z);
    Real nz = sign * (az * x + bz * y + cz * z);
    Normalize3(nx, ny, nz);
    out[3 * v] = static_cast<T>(nx);
    out[3 * v + 1] = static_cast<T>(ny);
    out[3 * v + 2] = static_cast<T>(nz);
  }
}

template <class T, class Real>
void ApplyTangents(const VertexStream& s, std::size_t first, std::size_t count, const Chunk<Real>& chunk)
{
  const int c = s.Components;
  const T* in = static_cast<const T*>(s.In) + c * first;
  T* out = static_cast<T*>(s.Out) + c * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const Real* b = chunk.Blend[v].m;
    const Real x = static_cast<Real>(in[c * v]);
    const Real y = static_cast<Real>(in[c * v + 1]);
    const Real z = static_cast<Real>(in[c * v + 2]);
    Real tx = b[0] * x + b[1] * y + b[2] * z;
    Real ty = b[4] * x + b[5] * y + b[6] * z;
    Real tz = b[8] * x + b[9] * y + b[10] * z;
    Normalize3(tx, ty, tz);
    out[c * v] = static_cast<T>(tx);
    out[c * v + 1] = static_cast<T>(ty);
    out[c * v + 2] = static_cast<T>(tz);
    if (c == 4)
    {
      out[c * v + 3] = in[c * v + 3];
    }
  }
}

template <class Real>
std::size_t RunTyped(const SkinningJob& job, const Affine34<Real>* palette, std::size_t begin,
  std::size_t end)
{
  Chunk<Real> chunk;
  std::size_t zero = 0;
  const std::size_t numberOfJoints = job.Palette.size();
  for (std::size_t first = begin; first < end; first += ChunkSize)
  {
    const std::size_t count = std::min(ChunkSize, end - first);
    for (std::size_t v = 0; v < count; ++v)
    {
      for (Real& x : chunk.Blend[v].m)
      {
        x = Real(0);
      }
      chunk.WeightSum[v] = Real(0);
    }
    for (const InfluenceSet& set : job.Influences)
    {
      WithType(set.JointType, [&](auto j) {
        using J = decltype(j);
        WithRealType(set.WeightType, [&](auto w) {
          using W = decltype(w);
          Accumulate<J, W, Real>(set, first, count, palette, numberOfJoints, chunk);
        });
      });
    }
    zero += FinishBlend(count, job.NormalizeWeights, chunk);
    WithRealType(job.Points.Type, [&](auto t) {
      ApplyPoints<decltype(t), Real>(job.Points, first, count, chunk);
    });
    if (job.Normals.In)
    {
      WithRealType(job.Normals.Type, [&](auto t) {
        ApplyNormals<decltype(t), Real>(job.Normals, first, count, chunk);
      });
    }
    if (job.Tangents.In)
    {
      WithRealType(job.Tangents.Type, [&](auto t) {
        ApplyTangents<decltype(t), Real>(job.Tangents, first, count, chunk);
      });
    }
  }
  return zero;
}

std::string CheckStream(const VertexStream& s, const char* what, bool tangent)
{
  if (!s.Out)
  {
    return std::string(what) + " has no output array";
  }
  if (!IsReal(s.Type))
  {
    return std::string(what) + " must be float or double";
  }
  if (s.Components != 3 && !(tangent && s.Components == 4))
  {
    return std::string(what) + (tangent ? " must have 3 or 4 components" : " must have 3 components");
  }
  return std::string();
}

} // namespace

std::string SkinningJob::Validate() const
{
  if (!this->Points.In)
  {
    return "no points to skin";
  }
  std::string e = CheckStream(this->Points, "points", false);
  if (e.empty() && this->Normals.In)
  {
    e = CheckStream(this->Normals, "normals", false);
  }
  if (e.empty() && this->Tangents.In)
  {
    e = CheckStream(this->Tangents, "tangents", true);
  }
  if (!e.empty())
  {
    return e;
  }
  if (this->Palette.empty())
  {
    return "the palette is empty";
  }
  for (std::size_t s = 0; s < this->Influences.size(); ++s)
  {
    const InfluenceSet& set = this->Influences[s];
    if ((!set.Joints || !set.Weights) && this->NumberOfVertices > 0)
    {
      return "influence set " + std::to_string(s) + " has no joint or weight array";
    }
    if (!IsInteger(set.JointType))
    {
      return "joint indices of influence set " + std::to_string(s) + " must be integers";
    }
    if (!IsReal(set.WeightType))
    {
      return "weights of influence set " + std::to_string(s) + " must be float or double";
    }
    if (set.Components < 1)
    {
      return "influence set " + std::to_string(s) + " has no components";
    }
  }
  return std::string();
}

std::size_t SkinningJob::Run(std::size_t begin, std::size_t end) const
{
  return RunTyped<double>(*this, this->Palette.data(), begin, end);
}

InfluenceReport CheckInfluences(
  Span<const InfluenceSet> sets, std::size_t numberOfVertices, std::size_t numberOfJoints)
{
  InfluenceReport report;
  std::vector<double> sums(numberOfVertices, 0.0);
  for (std::size_t s = 0; s < sets.size() && report.Error.empty(); ++s)
  {
    const InfluenceSet& set = sets[s];
    const int c = set.Components;
    WithType(set.JointType, [&](auto jt) {
      using J = decltype(jt);
      WithRealType(set.WeightType, [&](auto wt) {
        using W = decltype(wt);
        const J* joints = static_cast<const J*>(set.Joints);
        const W* weights = static_cast<const W*>(set.Weights);
        for (std::size_t v = 0; v < numberOfVertices; ++v)
        {
          for (int k = 0; k < c; ++k)
          {
            const double w = static_cast<double>(weights[v * c + k]);
            const J j = joints[v * c + k];
            if (!std::isfinite(w) || w < 0.0)
            {
              std::ostringstream os;
              os << "vertex " << v << " has weight " << w << " (WEIGHTS_" << s << " component "
                 << k << "); weights must be finite and non-negative";
              report.Error = os.str();
              return;
            }
            if (w != 0.0 && static_cast<std::uint64_t>(j) >= numberOfJoints)
            {
              std::ostringstream os;
              os << "vertex " << v << " references joint index " << +j << " (JOINTS_" << s
                 << " component " << k << ") but the skeleton has " << numberOfJoints
                 << " joints";
              report.Error = os.str();
              return;
            }
            sums[v] += w;
          }
        }
      });
    });
  }
  if (report.Error.empty())
  {
    for (double sum : sums)
    {
      report.ZeroWeightVertices += sum == 0.0 ? 1 : 0;
      report.NonUnitWeightVertices += (sum != 0.0 && std::abs(sum - 1.0) > 1e-3) ? 1 : 0;
    }
  }
  return report;
}

} // namespace armature
