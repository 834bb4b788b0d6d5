#include "ForwardKinematicsJob.h"

namespace armature
{

Mat4 AffineMultiply(const Mat4& a, const Mat4& b)
{
  Mat4 r;
  for (int col = 0; col < 4; ++col)
  {
    const glm::dvec4& bc = b[col];
    r[col] = a[0] * bc.x + a[1] * bc.y + a[2] * bc.z;
  }
  r[3] += a[3];
  // Keep the bottom row exact.
  r[0][3] = r[1][3] = r[2][3] = 0.0;
  r[3][3] = 1.0;
  return r;
}

std::string LocalToWorldJob::Validate() const
{
  const std::size_t n = this->Parents.size();
  if (this->Order.size() != n || this->Local.size() != n || this->World.size() != n)
  {
    return "Parents, Order, Local and World must have one entry per joint";
  }
  if (this->World.data() == this->Local.data() && n > 0)
  {
    return "World must not alias Local";
  }
  return std::string();
}

void LocalToWorldJob::Run() const
{
  for (const int j : this->Order)
  {
    const int p = this->Parents[j];
    this->World[j] = p < 0 ? this->Local[j] : AffineMultiply(this->World[p], this->Local[j]);
  }
}

std::string SkinningPaletteJob::Validate() const
{
  const std::size_t n = this->World.size();
  if (this->InverseBind.size() != n || this->Palette.size() != n)
  {
    return "World, InverseBind and Palette must have one entry per joint";
  }
  if (!this->Skinning.empty() && this->Skinning.size() != n)
  {
    return "Skinning must be empty or have one entry per joint";
  }
  return std::string();
}

void SkinningPaletteJob::Run() const
{
  for (std::size_t j = 0; j < this->World.size(); ++j)
  {
    const Mat4 s = AffineMultiply(this->World[j], this->InverseBind[j]);
    this->Palette[j] = ToAffine34<double>(s);
    if (!this->Skinning.empty())
    {
      this->Skinning[j] = s;
    }
  }
}

} // namespace armature
