// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonGlyphFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkSkeletonGlyphFilter);

vtkSkeletonGlyphFilter::vtkSkeletonGlyphFilter()
{
  this->SetNumberOfOutputPorts(2);
}

namespace
{
using Vec3 = std::array<double, 3>;

Vec3 Add(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec3 Scale(const Vec3& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
Vec3 Normalized(const Vec3& a)
{
  const double n = Norm(a);
  return n > 0 ? Scale(a, 1.0 / n) : Vec3{ 0, 0, 0 };
}
/// Linear part of a row-major 4x4 applied to a vector.
Vec3 ApplyLinear(const double m[16], const Vec3& v)
{
  return { m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
    m[4] * v[0] + m[5] * v[1] + m[6] * v[2],
    m[8] * v[0] + m[9] * v[1] + m[10] * v[2] };
}

/// One bone glyph: from Head along Axis for Length, the ring oriented by (U, V).
struct Bone
{
  Vec3 Head;
  Vec3 Axis;
  Vec3 U;
  Vec3 V;
  double Length;
  int Joint;
};

/// Triangles with per-point normals and per-cell joint / part tags, appended glyph by glyph.
struct GlyphMesh
{
  std::vector<Vec3> Points;
  std::vector<Vec3> Normals;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<int> CellJoint;
  std::vector<unsigned char> CellPart;

  vtkIdType AddPoint(const Vec3& p, const Vec3& n)
  {
    this->Points.push_back(p);
    this->Normals.push_back(n);
    return static_cast<vtkIdType>(this->Points.size() - 1);
  }
  void AddTriangle(vtkIdType a, vtkIdType b, vtkIdType c, int joint, unsigned char part)
  {
    this->Triangles.push_back({ a, b, c });
    this->CellJoint.push_back(joint);
    this->CellPart.push_back(part);
  }
  /// A flat-shaded triangle facing away from the bone axis (so faces read as facets).
  void AddFacet(Vec3 a, Vec3 b, Vec3 c, const Bone& bone)
  {
    Vec3 n = Cross(Sub(b, a), Sub(c, a));
    const Vec3 centroid = Scale(Add(Add(a, b), c), 1.0 / 3.0);
    const Vec3 onAxis = Add(bone.Head, Scale(bone.Axis, Dot(Sub(centroid, bone.Head), bone.Axis)));
    if (Dot(n, Sub(centroid, onAxis)) < 0)
    {
      std::swap(b, c);
      n = Scale(n, -1);
    }
    n = Normalized(n);
    const vtkIdType i = this->AddPoint(a, n);
    const vtkIdType j = this->AddPoint(b, n);
    const vtkIdType k = this->AddPoint(c, n);
    this->AddTriangle(i, j, k, bone.Joint, vtkSkeletonGlyphFilter::BONE);
  }
};

Vec3 BonePoint(const Bone& b, double along, double u, double v)
{
  return Add(b.Head,
    Add(Scale(b.Axis, along * b.Length), Add(Scale(b.U, u * b.Length), Scale(b.V, v * b.Length))));
}

// Blender's octahedral bone: head, a square ring at 1/10 of the length, tail.
void AddOctahedron(GlyphMesh& mesh, const Bone& b, double width)
{
  const Vec3 head = b.Head;
  const Vec3 tail = BonePoint(b, 1, 0, 0);
  Vec3 ring[4];
  for (int k = 0; k < 4; ++k)
  {
    const double u = (k == 0) ? width : (k == 2) ? -width : 0;
    const double v = (k == 1) ? width : (k == 3) ? -width : 0;
    // cppcheck-suppress containerOutOfBounds ; k < 4 indexes a C array of 4, not the std::array
    ring[k] = BonePoint(b, 0.1, u, v);
  }
  for (int k = 0; k < 4; ++k)
  {
    // cppcheck-suppress containerOutOfBounds
    mesh.AddFacet(head, ring[(k + 1) % 4], ring[k], b);
    // cppcheck-suppress containerOutOfBounds
    mesh.AddFacet(tail, ring[k], ring[(k + 1) % 4], b);
  }
}

// A smooth cone frustum from radius `width` at the head to a quarter of it at the tail, capped.
void AddTaperedBone(GlyphMesh& mesh, const Bone& b, double width, int sides)
{
  const double r0 = width;
  const double r1 = 0.25 * width;
  // Side normals lean towards the tail by the cone's half-angle.
  const double lean = std::atan2((r0 - r1), 1.0);
  const Vec3 tailCenter = BonePoint(b, 1, 0, 0);
  const Vec3 backward = Scale(b.Axis, -1);
  std::vector<vtkIdType> headRing(sides), tailRing(sides), headCap(sides), tailCap(sides);
  for (int k = 0; k < sides; ++k)
  {
    const double a = 2.0 * vtkMath::Pi() * k / sides;
    const double c = std::cos(a), s = std::sin(a);
    const Vec3 radial = Add(Scale(b.U, c), Scale(b.V, s));
    const Vec3 n = Add(Scale(radial, std::cos(lean)), Scale(b.Axis, std::sin(lean)));
    const Vec3 p0 = BonePoint(b, 0, r0 * c, r0 * s);
    const Vec3 p1 = BonePoint(b, 1, r1 * c, r1 * s);
    headRing[k] = mesh.AddPoint(p0, n);
    tailRing[k] = mesh.AddPoint(p1, n);
    headCap[k] = mesh.AddPoint(p0, backward);
    tailCap[k] = mesh.AddPoint(p1, b.Axis);
  }
  const vtkIdType hc = mesh.AddPoint(b.Head, backward);
  const vtkIdType tc = mesh.AddPoint(tailCenter, b.Axis);
  for (int k = 0; k < sides; ++k)
  {
    const int l = (k + 1) % sides;
    // Counter-clockwise seen from outside: (U, V, Axis) is right-handed.
    mesh.AddTriangle(headRing[k], headRing[l], tailRing[l], b.Joint, vtkSkeletonGlyphFilter::BONE);
    mesh.AddTriangle(headRing[k], tailRing[l], tailRing[k], b.Joint, vtkSkeletonGlyphFilter::BONE);
    mesh.AddTriangle(hc, headCap[l], headCap[k], b.Joint, vtkSkeletonGlyphFilter::BONE);
    mesh.AddTriangle(tc, tailCap[k], tailCap[l], b.Joint, vtkSkeletonGlyphFilter::BONE);
  }
}

/// Ring axes perpendicular to `axis`, taken from the joint's world axes when known so that a
/// roll about the bone shows; any perpendicular pair otherwise.
void RingFrame(const Vec3& axis, const double* poseWorld, Vec3& u, Vec3& v)
{
  double best = 0;
  if (poseWorld)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 column = { poseWorld[k], poseWorld[4 + k], poseWorld[8 + k] };
      const Vec3 perpendicular = Sub(column, Scale(axis, Dot(column, axis)));
      const double n = Norm(perpendicular) / std::max(Norm(column), 1e-300);
      if (n > best + 1e-9)
      {
        best = n;
        u = Normalized(perpendicular);
      }
    }
  }
  if (best < 1e-6)
  {
    double a[3] = { axis[0], axis[1], axis[2] }, p[3], q[3];
    vtkMath::Perpendiculars(a, p, q, 0);
    u = { p[0], p[1], p[2] };
  }
  v = Cross(axis, u);
}
} // namespace

void vtkSkeletonGlyphFilter::SetHiddenJoints(vtkIdList* joints)
{
  std::vector<vtkIdType> hidden;
  for (vtkIdType i = 0; joints && i < joints->GetNumberOfIds(); ++i)
  {
    hidden.push_back(joints->GetId(i));
  }
  std::sort(hidden.begin(), hidden.end());
  hidden.erase(std::unique(hidden.begin(), hidden.end()), hidden.end());
  if (hidden != this->HiddenJoints)
  {
    this->HiddenJoints = hidden;
    this->Modified();
  }
}

void vtkSkeletonGlyphFilter::GetHiddenJoints(vtkIdList* joints)
{
  if (!joints)
  {
    return;
  }
  joints->Reset();
  for (vtkIdType j : this->HiddenJoints)
  {
    joints->InsertNextId(j);
  }
}

void vtkSkeletonGlyphFilter::HideNonSkinJoints(vtkGLTFCharacterReader* reader)
{
  if (!reader)
  {
    return;
  }
  reader->Update(1);
  const vtkIdType joints = reader->GetSkeletonOutput()->GetNumberOfPoints();
  std::vector<char> used(static_cast<std::size_t>(joints), 0);
  vtkNew<vtkIdList> skinJoints;
  for (int s = 0; s < reader->GetNumberOfSkins(); ++s)
  {
    reader->GetSkinJoints(s, skinJoints);
    for (vtkIdType i = 0; i < skinJoints->GetNumberOfIds(); ++i)
    {
      if (skinJoints->GetId(i) >= 0 && skinJoints->GetId(i) < joints)
      {
        used[static_cast<std::size_t>(skinJoints->GetId(i))] = 1;
      }
    }
  }
  for (int b = 0; b < reader->GetNumberOfPrimitives(); ++b)
  {
    const int joint = reader->GetPrimitiveJoint(b);
    if (joint >= 0 && joint < joints)
    {
      used[static_cast<std::size_t>(joint)] = 1;
    }
  }
  vtkNew<vtkIdList> hidden;
  for (vtkIdType j = 0; j < joints; ++j)
  {
    if (!used[static_cast<std::size_t>(j)])
    {
      hidden->InsertNextId(j);
    }
  }
  this->SetHiddenJoints(hidden);
}

int vtkSkeletonGlyphFilter::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* jointsOutput = vtkPolyData::GetData(outputVector, 1);
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  const vtkIdType numberOfJoints = input->GetNumberOfPoints();
  const int joints = static_cast<int>(numberOfJoints);

  // Parents: JointParent, or the (parent, child) lines of the data contract.
  std::vector<int> parent(joints, -1);
  if (vtkDataArray* jp = input->GetPointData()->GetArray("JointParent"))
  {
    if (jp->GetNumberOfTuples() != numberOfJoints || jp->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro(<< "JointParent has " << jp->GetNumberOfTuples() << " tuples of "
                    << jp->GetNumberOfComponents() << " components, expected " << numberOfJoints
                    << " of 1");
      return 0;
    }
    for (int j = 0; j < joints; ++j)
    {
      parent[j] = static_cast<int>(jp->GetComponent(j, 0));
    }
  }
  else if (vtkCellArray* lines = input->GetLines())
  {
    vtkNew<vtkIdList> ids;
    for (lines->InitTraversal(); lines->GetNextCell(ids);)
    {
      if (ids->GetNumberOfIds() == 2 && ids->GetId(1) >= 0 && ids->GetId(1) < numberOfJoints)
      {
        parent[ids->GetId(1)] = static_cast<int>(ids->GetId(0));
      }
    }
  }
  for (int j = 0; j < joints; ++j)
  {
    if (parent[j] < -1 || parent[j] >= joints || parent[j] == j)
    {
      vtkErrorMacro(<< "joint " << j << " has parent " << parent[j] << ", expected -1 or a "
                    << "joint index below " << joints << " other than its own");
      return 0;
    }
  }

  auto matrices = [&](const char* name) -> vtkDataArray*
  {
    vtkDataArray* a = input->GetPointData()->GetArray(name);
    return (a && a->GetNumberOfComponents() == 16 && a->GetNumberOfTuples() == numberOfJoints)
      ? a
      : nullptr;
  };
  vtkDataArray* poseWorldArray = matrices("PoseWorld");
  vtkDataArray* restLocalArray = matrices("RestLocal");
  std::vector<double> poseWorld(poseWorldArray ? 16 * joints : 0);
  std::vector<double> restLocal(restLocalArray ? 16 * joints : 0);
  for (int j = 0; j < joints; ++j)
  {
    if (poseWorldArray)
    {
      poseWorldArray->GetTuple(j, &poseWorld[16 * j]);
    }
    if (restLocalArray)
    {
      restLocalArray->GetTuple(j, &restLocal[16 * j]);
    }
  }
  std::vector<Vec3> position(joints);
  for (int j = 0; j < joints; ++j)
  {
    input->GetPoint(j, position[j].data());
  }

  // Bones: parent -> child, then leaf bones.
  std::vector<Bone> bones;
  std::vector<int> children(joints, 0);
  std::vector<double> incoming(joints, 0.0);
  double totalLength = 0;
  int counted = 0;
  for (int c = 0; c < joints; ++c)
  {
    const int p = parent[c];
    if (p < 0)
    {
      continue;
    }
    ++children[p];
    const Vec3 d = Sub(position[c], position[p]);
    const double length = Norm(d);
    incoming[c] = length;
    if (length <= 0 || !std::isfinite(length))
    {
      continue; // coincident joints: nothing to draw between them
    }
    totalLength += length;
    ++counted;
    Bone b{ position[p], Scale(d, 1.0 / length), {}, {}, length, p };
    RingFrame(b.Axis, poseWorldArray ? &poseWorld[16 * p] : nullptr, b.U, b.V);
    bones.push_back(b);
  }
  if (this->GenerateLeafBones && this->LeafBoneLength > 0)
  {
    for (int c = 0; c < joints; ++c)
    {
      const int p = parent[c];
      if (p < 0 || children[c] > 0 || incoming[c] <= 0)
      {
        continue;
      }
      // The incoming bone's bind-pose direction in the leaf's own frame, R_rest^-1 t, turned
      // by the leaf's world rotation: a rotation of the leaf joint turns its leaf bone.
      Vec3 axis = Sub(position[c], position[p]);
      if (poseWorldArray && restLocalArray)
      {
        const double* r = &restLocal[16 * c];
        double linear[3][3] = { { r[0], r[1], r[2] }, { r[4], r[5], r[6] }, { r[8], r[9], r[10] } };
        double inverse[3][3];
        if (std::abs(vtkMath::Determinant3x3(linear)) > 1e-12)
        {
          vtkMath::Invert3x3(linear, inverse);
          double t[3] = { r[3], r[7], r[11] }, local[3];
          vtkMath::Multiply3x3(inverse, t, local);
          const Vec3 world = ApplyLinear(&poseWorld[16 * c], { local[0], local[1], local[2] });
          if (Norm(world) > 0)
          {
            axis = world;
          }
        }
      }
      axis = Normalized(axis);
      Bone b{ position[c], axis, {}, {}, this->LeafBoneLength * incoming[c], c };
      RingFrame(b.Axis, poseWorldArray ? &poseWorld[16 * c] : nullptr, b.U, b.V);
      bones.push_back(b);
    }
  }

  // The length a joint's sphere is sized by: its own (longest outgoing) bone, else its
  // incoming bone, else the mean bone, else 1.
  const double meanLength = counted > 0 ? totalLength / counted : 1.0;
  std::vector<double> ownLength(joints, 0.0);
  for (const Bone& b : bones)
  {
    ownLength[b.Joint] = std::max(ownLength[b.Joint], b.Length);
  }
  for (int j = 0; j < joints; ++j)
  {
    if (ownLength[j] <= 0)
    {
      ownLength[j] = incoming[j] > 0 ? incoming[j] : meanLength;
    }
  }

  std::vector<char> hidden(joints, 0);
  for (vtkIdType j : this->HiddenJoints)
  {
    if (j >= 0 && j < numberOfJoints)
    {
      hidden[j] = 1;
    }
  }
  // A glTF skeleton, also saved as .vtp, marks the joints its skins use: the other nodes
  // ("Z_UP", "Armature") would draw a bone from the scene origin to the hips.
  vtkDataArray* inSkin = input->GetPointData()->GetArray("JointInSkin");
  if (inSkin && inSkin->GetNumberOfComponents() == 1 &&
    inSkin->GetNumberOfTuples() == numberOfJoints)
  {
    for (int j = 0; j < joints; ++j)
    {
      if (inSkin->GetComponent(j, 0) == 0)
      {
        hidden[j] = 1;
      }
    }
  }

  GlyphMesh mesh;
  if (this->GenerateBones)
  {
    for (const Bone& b : bones)
    {
      if (hidden[b.Joint])
      {
        continue;
      }
      if (this->BoneShape == TAPERED)
      {
        AddTaperedBone(mesh, b, this->BoneWidth, this->ThetaResolution);
      }
      else
      {
        AddOctahedron(mesh, b, this->BoneWidth);
      }
    }
  }
  this->UpdateProgress(0.5);
  if (this->GenerateJoints && this->JointRadius > 0)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(this->ThetaResolution);
    sphere->SetPhiResolution(this->PhiResolution);
    sphere->Update();
    vtkPolyData* unit = sphere->GetOutput();
    vtkDataArray* unitNormals = unit->GetPointData()->GetNormals();
    const vtkIdType n = unit->GetNumberOfPoints();
    for (int j = 0; j < joints; ++j)
    {
      if (hidden[j])
      {
        continue;
      }
      const double radius = this->JointRadius * ownLength[j];
      const vtkIdType offset = static_cast<vtkIdType>(mesh.Points.size());
      for (vtkIdType i = 0; i < n; ++i)
      {
        Vec3 p, nrm;
        unit->GetPoint(i, p.data());
        unitNormals->GetTuple(i, nrm.data());
        mesh.AddPoint(Add(position[j], Scale(p, radius)), nrm);
      }
      vtkNew<vtkIdList> ids;
      vtkCellArray* polys = unit->GetPolys();
      for (polys->InitTraversal(); polys->GetNextCell(ids);)
      {
        for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
        {
          mesh.AddTriangle(
            offset + ids->GetId(0), offset + ids->GetId(k), offset + ids->GetId(k + 1), j, JOINT);
        }
      }
    }
  }

  // Copy into the output.
  vtkNew<vtkPoints> points;
  if (this->OutputPointsPrecision == DEFAULT_PRECISION)
  {
    points->SetDataType(input->GetPoints()->GetDataType());
  }
  else
  {
    points->SetDataType(this->OutputPointsPrecision == DOUBLE_PRECISION ? VTK_DOUBLE : VTK_FLOAT);
  }
  const vtkIdType np = static_cast<vtkIdType>(mesh.Points.size());
  points->SetNumberOfPoints(np);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    points->SetPoint(i, mesh.Points[i].data());
    normals->SetTuple(i, mesh.Normals[i].data());
  }
  const vtkIdType nc = static_cast<vtkIdType>(mesh.Triangles.size());
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(nc, 3 * nc);
  vtkNew<vtkIntArray> jointId;
  jointId->SetName("JointId");
  jointId->SetNumberOfTuples(nc);
  vtkNew<vtkUnsignedCharArray> part;
  part->SetName("SkeletonPart");
  part->SetNumberOfTuples(nc);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    polys->InsertNextCell(3, mesh.Triangles[c].data());
    jointId->SetValue(c, mesh.CellJoint[c]);
    part->SetValue(c, mesh.CellPart[c]);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(normals);
  output->GetCellData()->AddArray(jointId);
  output->GetCellData()->AddArray(part);

  // Port 1: the drawn joints as vertices, with their names, for labels.
  vtkNew<vtkPoints> jointPoints;
  jointPoints->SetDataType(points->GetDataType());
  vtkNew<vtkCellArray> jointVerts;
  vtkNew<vtkIntArray> jointIds;
  jointIds->SetName("JointId");
  auto* names = vtkStringArray::SafeDownCast(input->GetPointData()->GetAbstractArray("JointName"));
  vtkNew<vtkStringArray> jointNames;
  jointNames->SetName("JointName");
  for (int j = 0; j < joints; ++j)
  {
    if (hidden[j])
    {
      continue;
    }
    const bool root = parent[j] < 0 || hidden[parent[j]];
    if (this->LabeledJoints == MAJOR_JOINTS && !root && children[j] == 1)
    {
      continue; // a joint in the middle of a chain
    }
    const vtkIdType id = jointPoints->InsertNextPoint(position[j].data());
    jointVerts->InsertNextCell(1, &id);
    jointIds->InsertNextValue(j);
    if (names && names->GetNumberOfValues() == numberOfJoints)
    {
      jointNames->InsertNextValue(names->GetValue(j));
    }
  }
  jointsOutput->SetPoints(jointPoints);
  jointsOutput->SetVerts(jointVerts);
  jointsOutput->GetPointData()->AddArray(jointIds);
  if (jointNames->GetNumberOfValues() == jointPoints->GetNumberOfPoints())
  {
    jointsOutput->GetPointData()->AddArray(jointNames);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSkeletonGlyphFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BoneShape: " << (this->BoneShape == TAPERED ? "TAPERED" : "OCTAHEDRAL") << "\n";
  os << indent << "BoneWidth: " << this->BoneWidth << "\n";
  os << indent << "JointRadius: " << this->JointRadius << "\n";
  os << indent << "GenerateBones: " << this->GenerateBones << "\n";
  os << indent << "GenerateJoints: " << this->GenerateJoints << "\n";
  os << indent << "GenerateLeafBones: " << this->GenerateLeafBones << "\n";
  os << indent << "LeafBoneLength: " << this->LeafBoneLength << "\n";
  os << indent << "ThetaResolution: " << this->ThetaResolution << "\n";
  os << indent << "PhiResolution: " << this->PhiResolution << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "LabeledJoints: " << (this->LabeledJoints == MAJOR_JOINTS ? "MAJOR" : "ALL")
     << "\n";
  os << indent << "HiddenJoints:";
  for (vtkIdType j : this->HiddenJoints)
  {
    os << " " << j;
  }
  os << "\n";
}
