#include "DualQuaternionSkinningJob.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace armature
{

namespace
{

// --- Palette preparation -------------------------------------------------------------------

// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations: a (row-major) is
// destroyed, d receives the eigenvalues and the columns of v the eigenvectors.
void SymmetricEigen(double a[3][3], double v[3][3], double d[3])
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      v[r][c] = r == c ? 1.0 : 0.0;
    }
  }
  for (int sweep = 0; sweep < 64; ++sweep)
  {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-36 * diag || off == 0.0)
    {
      break;
    }
    for (int p = 0; p < 2; ++p)
    {
      for (int q = p + 1; q < 3; ++q)
      {
        const double apq = a[p][q];
        if (apq == 0.0)
        {
          continue;
        }
        const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
        const double t =
          (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (int k = 0; k < 3; ++k)
        {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    d[i] = a[i][i];
  }
}

// Any unit vector perpendicular to unit u.
glm::dvec3 Perpendicular(const glm::dvec3& u)
{
  const glm::dvec3 axis = std::abs(u.x) < 0.6
    ? glm::dvec3(1, 0, 0)
    : (std::abs(u.y) < 0.6 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  return glm::normalize(glm::cross(u, axis));
}

// The rotation nearest to a (the orthogonal polar factor, made proper): a = U S V^T by the
// eigen-decomposition of a^T a, R = U V^T, with U's last column flipped when det(U V^T) < 0.
// Rank-deficient a (a bone scaled to zero) completes U by cross products.
glm::dmat3 NearestRotation(const glm::dmat3& a)
{
  const glm::dmat3 ata = glm::transpose(a) * a;
  double m[3][3], v[3][3], d[3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[r][c] = ata[c][r];
    }
  }
  SymmetricEigen(m, v, d);
  int order[3] = { 0, 1, 2 };
  std::sort(order, order + 3, [&](int x, int y) { return d[x] > d[y]; });
  glm::dvec3 vc[3];
  double sigma[3];
  for (int i = 0; i < 3; ++i)
  {
    const int k = order[i];
    vc[i] = glm::dvec3(v[0][k], v[1][k], v[2][k]);
    sigma[i] = std::sqrt(std::max(d[k], 0.0));
  }
  // Re-orthonormalise V (Jacobi keeps it orthogonal to rounding).
  vc[0] = glm::normalize(vc[0]);
  vc[1] = glm::normalize(vc[1] - glm::dot(vc[1], vc[0]) * vc[0]);
  vc[2] = glm::cross(vc[0], vc[1]); // det V = +1
  if (!(sigma[0] > 0.0))
  {
    return glm::dmat3(1.0); // the zero matrix: any rotation; take the identity
  }
  const double eps = 1e-12 * sigma[0];
  glm::dvec3 u[3];
  u[0] = glm::normalize(a * vc[0]);
  if (sigma[1] > eps)
  {
    const glm::dvec3 w = a * vc[1];
    u[1] = glm::normalize(w - glm::dot(w, u[0]) * u[0]);
  }
  else
  {
    u[1] = Perpendicular(u[0]);
  }
  u[2] = glm::cross(u[0], u[1]); // det U = det V = +1, so det R = +1
  // R = U V^T = sum_i u_i v_i^T.
  glm::dmat3 r(0.0);
  for (int i = 0; i < 3; ++i)
  {
    r += glm::outerProduct(u[i], vc[i]);
  }
  return r;
}

Affine34<double> Identity34()
{
  Affine34<double> r{};
  r.m[0] = r.m[5] = r.m[10] = 1.0;
  return r;
}

// --- The kernel ------------------------------------------------------------------------------

template <class F>
void WithJointType(ScalarType t, F&& f)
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
    default:
      f(std::uint64_t{});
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

bool IsInteger(ScalarType t)
{
  return t != ScalarType::Float32 && t != ScalarType::Float64;
}

bool IsReal(ScalarType t)
{
  return t == ScalarType::Float32 || t == ScalarType::Float64;
}

// As in SkinningJob: influences accumulate chunk by chunk into a small buffer that stays in
// L1, the per-vertex blend is then turned into a 3x4 matrix, and the streams go through it.
constexpr std::size_t ChunkSize = 64;
constexpr std::int64_t NoJoint = -1;
constexpr std::int64_t SeveralJoints = -2;

struct Chunk
{
  double Real[ChunkSize][4];
  double Dual[ChunkSize][4];
  double Stretch[ChunkSize][12];
  double WeightSum[ChunkSize];
  std::int64_t Joint[ChunkSize];  // the single joint, NoJoint or SeveralJoints
  const double* First[ChunkSize]; // real part of the first influence (hemisphere)
  Affine34<double> Blend[ChunkSize];
};

template <class J, class W>
void Accumulate(const InfluenceSet& set,
  std::size_t first,
  std::size_t count,
  const DualQuaternionJoint* palette,
  std::size_t numberOfJoints,
  bool stretch,
  Chunk& chunk)
{
  const int c = set.Components;
  const J* joints = static_cast<const J*>(set.Joints) + first * c;
  const W* weights = static_cast<const W*>(set.Weights) + first * c;
  for (std::size_t v = 0; v < count; ++v)
  {
    double* real = chunk.Real[v];
    double* dual = chunk.Dual[v];
    for (int k = 0; k < c; ++k)
    {
      const double w = static_cast<double>(weights[v * c + k]);
      const J j = joints[v * c + k];
      if (w == 0.0 || static_cast<std::uint64_t>(j) >= numberOfJoints)
      {
        continue;
      }
      const auto index = static_cast<std::int64_t>(j);
      const DualQuaternionJoint& joint = palette[index];
      if (chunk.Joint[v] == NoJoint)
      {
        chunk.Joint[v] = index;
        chunk.First[v] = joint.Real;
      }
      else if (chunk.Joint[v] != index)
      {
        chunk.Joint[v] = SeveralJoints;
      }
      const double* r0 = chunk.First[v];
      const double* r = joint.Real;
      const double dot = r0[0] * r[0] + r0[1] * r[1] + r0[2] * r[2] + r0[3] * r[3];
      const double sw = dot < 0.0 ? -w : w;
      for (int i = 0; i < 4; ++i)
      {
        real[i] += sw * r[i];
        dual[i] += sw * joint.Dual[i];
      }
      if (stretch)
      {
        double* s = chunk.Stretch[v];
        const double* p = joint.Stretch.m;
        for (int i = 0; i < 12; ++i)
        {
          s[i] += w * p[i];
        }
      }
      chunk.WeightSum[v] += w;
    }
  }
}

// Turns each vertex's blend into its 3x4 matrix. Returns the number of unweighted vertices.
std::size_t FinishBlend(std::size_t count,
  const DualQuaternionJoint* palette,
  bool stretch,
  Chunk& chunk)
{
  std::size_t zero = 0;
  for (std::size_t v = 0; v < count; ++v)
  {
    double* b = chunk.Blend[v].m;
    const std::int64_t joint = chunk.Joint[v];
    if (joint == NoJoint)
    {
      chunk.Blend[v] = Identity34();
      ++zero;
      continue;
    }
    if (joint != SeveralJoints)
    {
      chunk.Blend[v] = palette[joint].Matrix;
      continue;
    }
    const double* q = chunk.Real[v];
    const double* e = chunk.Dual[v];
    const double inv = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double x = q[0] * inv, y = q[1] * inv, z = q[2] * inv, w = q[3] * inv;
    const double ex = e[0] * inv, ey = e[1] * inv, ez = e[2] * inv, ew = e[3] * inv;
    // Rotation of the unit quaternion (x, y, z, w), row-major.
    const double r[9] = { 1 - 2 * (y * y + z * z),
      2 * (x * y - w * z),
      2 * (x * z + w * y),
      2 * (x * y + w * z),
      1 - 2 * (x * x + z * z),
      2 * (y * z - w * x),
      2 * (x * z - w * y),
      2 * (y * z + w * x),
      1 - 2 * (x * x + y * y) };
    // Translation 2 (w e_v - e_w q_v + q_v x e_v): exact also when the blended dual part is
    // not orthogonal to the real part (Kavan et al., section 3).
    const double t[3] = { 2 * (w * ex - ew * x + (y * ez - z * ey)),
      2 * (w * ey - ew * y + (z * ex - x * ez)),
      2 * (w * ez - ew * z + (x * ey - y * ex)) };
    if (!stretch)
    {
      for (int row = 0; row < 3; ++row)
      {
        b[4 * row] = r[3 * row];
        b[4 * row + 1] = r[3 * row + 1];
        b[4 * row + 2] = r[3 * row + 2];
        b[4 * row + 3] = t[row];
      }
      continue;
    }
    // [R | t] * K_b, K_b = sum w K / sum w.
    const double is = 1.0 / chunk.WeightSum[v];
    const double* k = chunk.Stretch[v];
    for (int row = 0; row < 3; ++row)
    {
      for (int col = 0; col < 4; ++col)
      {
        b[4 * row + col] =
          (r[3 * row] * k[col] + r[3 * row + 1] * k[4 + col] + r[3 * row + 2] * k[8 + col]) * is +
          (col == 3 ? t[row] : 0.0);
      }
    }
  }
  return zero;
}

template <class T>
void ApplyPoints(const VertexStream& s, std::size_t first, std::size_t count, const Chunk& chunk)
{
  const T* in = static_cast<const T*>(s.In) + 3 * first;
  T* out = static_cast<T*>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const double* b = chunk.Blend[v].m;
    const double x = static_cast<double>(in[3 * v]);
    const double y = static_cast<double>(in[3 * v + 1]);
    const double z = static_cast<double>(in[3 * v + 2]);
    out[3 * v] = static_cast<T>(b[0] * x + b[1] * y + b[2] * z + b[3]);
    out[3 * v + 1] = static_cast<T>(b[4] * x + b[5] * y + b[6] * z + b[7]);
    out[3 * v + 2] = static_cast<T>(b[8] * x + b[9] * y + b[10] * z + b[11]);
  }
}

inline void Normalize3(double& x, double& y, double& z)
{
  const double len2 = x * x + y * y + z * z;
  if (len2 > 0.0)
  {
    const double inv = 1.0 / std::sqrt(len2);
    x *= inv;
    y *= inv;
    z *= inv;
  }
}

template <class T>
void ApplyNormals(const VertexStream& s, std::size_t first, std::size_t count, const Chunk& chunk)
{
  const T* in = static_cast<const T*>(s.In) + 3 * first;
  T* out = static_cast<T*>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const double* b = chunk.Blend[v].m;
    const double c0x = b[0], c0y = b[4], c0z = b[8];
    const double c1x = b[1], c1y = b[5], c1z = b[9];
    const double c2x = b[2], c2y = b[6], c2z = b[10];
    // Cofactor columns c1 x c2, c2 x c0, c0 x c1 (for a rotation: the rotation itself).
    const double ax = c1y * c2z - c1z * c2y, ay = c1z * c2x - c1x * c2z, az = c1x * c2y - c1y * c2x;
    const double bx = c2y * c0z - c2z * c0y, by = c2z * c0x - c2x * c0z, bz = c2x * c0y - c2y * c0x;
    const double cx = c0y * c1z - c0z * c1y, cy = c0z * c1x - c0x * c1z, cz = c0x * c1y - c0y * c1x;
    const double det = c0x * ax + c0y * ay + c0z * az;
    const double sign = det < 0.0 ? -1.0 : 1.0;
    const double x = static_cast<double>(in[3 * v]);
    const double y = static_cast<double>(in[3 * v + 1]);
    const double z = static_cast<double>(in[3 * v + 2]);
    double nx = sign * (ax * x + bx * y + cx * z);
    double ny = sign * (ay * x + by * y + cy * z);
    double nz = sign * (az * x + bz * y + cz * z);
    Normalize3(nx, ny, nz);
    out[3 * v] = static_cast<T>(nx);
    out[3 * v + 1] = static_cast<T>(ny);
    out[3 * v + 2] = static_cast<T>(nz);
  }
}

template <class T>
void ApplyTangents(const VertexStream& s, std::size_t first, std::size_t count, const Chunk& chunk)
{
  const int c = s.Components;
  const T* in = static_cast<const T*>(s.In) + c * first;
  T* out = static_cast<T*>(s.Out) + c * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const double* b = chunk.Blend[v].m;
    const double x = static_cast<double>(in[c * v]);
    const double y = static_cast<double>(in[c * v + 1]);
    const double z = static_cast<double>(in[c * v + 2]);
    double tx = b[0] * x + b[1] * y + b[2] * z;
    double ty = b[4] * x + b[5] * y + b[6] * z;
    double tz = b[8] * x + b[9] * y + b[10] * z;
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
    return std::string(what) +
      (tangent ? " must have 3 or 4 components" : " must have 3 components");
  }
  return std::string();
}

} // namespace

std::string DualQuaternionPalette::Build(Span<const Mat4> skinning, Span<const Vec3> pivots)
{
  if (!pivots.empty() && pivots.size() != skinning.size())
  {
    return "the pivots must be empty or one per joint";
  }
  this->Joints.resize(skinning.size());
  this->AllRigid = true;
  for (std::size_t j = 0; j < skinning.size(); ++j)
  {
    const Mat4& s = skinning[j];
    if (!IsFinite(s) || !IsAffine(s))
    {
      return "the skinning matrix of joint " + std::to_string(j) + " " + CheckTransform(s);
    }
    DualQuaternionJoint& out = this->Joints[j];
    out.Matrix = ToAffine34<double>(s);
    const glm::dmat3 a(s);
    const glm::dvec3 t(s[3]);
    const Quat q = glm::normalize(glm::quat_cast(NearestRotation(a)));
    // The rotation actually represented by q, so that C K reproduces S to rounding.
    const glm::dmat3 r = glm::mat3_cast(q);
    const glm::dmat3 p = glm::transpose(r) * a; // stretch / shear (reflection when S mirrors)
    double deviation = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      for (int row = 0; row < 3; ++row)
      {
        deviation = std::max(deviation, std::abs(p[c][row] - (c == row ? 1.0 : 0.0)));
      }
    }
    out.Rigid = deviation <= 1e-10;
    glm::dvec3 rigidT = t;
    if (out.Rigid)
    {
      out.Stretch = Identity34();
    }
    else
    {
      // K = [P | c - P c] fixes the pivot; C = [R | S(c) - R c] then maps c where S does.
      const glm::dvec3 c = pivots.empty() ? glm::dvec3(0.0) : pivots[j];
      const glm::dvec3 k = c - p * c;
      for (int row = 0; row < 3; ++row)
      {
        for (int col = 0; col < 3; ++col)
        {
          out.Stretch.m[4 * row + col] = p[col][row];
        }
        out.Stretch.m[4 * row + 3] = k[row];
      }
      rigidT = a * c + t - r * c;
      this->AllRigid = false;
    }
    // Dual part 0.5 * (t, 0) * q.
    const Quat d = 0.5 * (Quat(0.0, rigidT.x, rigidT.y, rigidT.z) * q);
    out.Real[0] = q.x;
    out.Real[1] = q.y;
    out.Real[2] = q.z;
    out.Real[3] = q.w;
    out.Dual[0] = d.x;
    out.Dual[1] = d.y;
    out.Dual[2] = d.z;
    out.Dual[3] = d.w;
  }
  return std::string();
}

void BindPositions(Span<const Mat4> inverseBind, std::vector<Vec3>& out)
{
  out.resize(inverseBind.size());
  for (std::size_t j = 0; j < inverseBind.size(); ++j)
  {
    out[j] = Vec3(AffineInverse(inverseBind[j])[3]);
  }
}

std::string DualQuaternionSkinningJob::Validate() const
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
  if (!this->Palette || this->Palette->Joints.empty())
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

std::size_t DualQuaternionSkinningJob::Run(std::size_t begin, std::size_t end) const
{
  const DualQuaternionJoint* palette = this->Palette->Joints.data();
  const std::size_t numberOfJoints = this->Palette->Joints.size();
  const bool stretch = !this->Palette->AllRigid;
  Chunk chunk;
  std::size_t zero = 0;
  for (std::size_t first = begin; first < end; first += ChunkSize)
  {
    const std::size_t count = std::min(ChunkSize, end - first);
    for (std::size_t v = 0; v < count; ++v)
    {
      for (int i = 0; i < 4; ++i)
      {
        chunk.Real[v][i] = 0.0;
        chunk.Dual[v][i] = 0.0;
      }
      if (stretch)
      {
        for (double& x : chunk.Stretch[v])
        {
          x = 0.0;
        }
      }
      chunk.WeightSum[v] = 0.0;
      chunk.Joint[v] = NoJoint;
      chunk.First[v] = nullptr;
    }
    for (const InfluenceSet& set : this->Influences)
    {
      WithJointType(set.JointType,
        [&](auto j)
        {
          using J = decltype(j);
          WithRealType(set.WeightType,
            [&](auto w)
            {
              using W = decltype(w);
              Accumulate<J, W>(set, first, count, palette, numberOfJoints, stretch, chunk);
            });
        });
    }
    zero += FinishBlend(count, palette, stretch, chunk);
    WithRealType(this->Points.Type,
      [&](auto t) { ApplyPoints<decltype(t)>(this->Points, first, count, chunk); });
    if (this->Normals.In)
    {
      WithRealType(this->Normals.Type,
        [&](auto t) { ApplyNormals<decltype(t)>(this->Normals, first, count, chunk); });
    }
    if (this->Tangents.In)
    {
      WithRealType(this->Tangents.Type,
        [&](auto t) { ApplyTangents<decltype(t)>(this->Tangents, first, count, chunk); });
    }
  }
  return zero;
}

} // namespace armature
