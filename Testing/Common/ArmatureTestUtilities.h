// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Helpers for the VTK-level tests: error capture and building data-contract inputs by hand
// (without the library's own builder, so the filters are checked against independent data).
#ifndef ArmatureTestUtilities_h
#define ArmatureTestUtilities_h

#include "ArmatureTestReference.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtksys/SystemTools.hxx"

#include <iostream>
#include <string>
#include <vector>

namespace armature_test
{

/// The test's temporary directory: -T, else VTK_TEMP_DIR, else ".".
inline std::string TestTemporaryDirectory(int argc, char* argv[])
{
  char* temp = vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", ".");
  const std::string dir = temp;
  delete[] temp;
  return dir;
}

/// The folder `name` in the test's temporary directory, removed and made anew, empty.
inline std::string FreshTestDirectory(int argc, char* argv[], const std::string& name)
{
  const std::string dir = TestTemporaryDirectory(argc, argv) + "/" + name;
  vtksys::SystemTools::RemoveADirectory(dir);
  vtksys::SystemTools::MakeDirectory(dir);
  return dir;
}

/// Records ErrorEvent and WarningEvent messages of the objects it observes.
class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) += text + "\n";
  }
  void Observe(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this);
    o->AddObserver(vtkCommand::WarningEvent, this);
  }
  /// Also silences the executive's "returned failure" report, expected in error tests.
  void Observe(vtkAlgorithm* a)
  {
    this->Observe(static_cast<vtkObject*>(a));
    this->Observe(static_cast<vtkObject*>(a->GetExecutive()));
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  bool HasError(const std::string& what) const
  {
    return this->Errors.find(what) != std::string::npos;
  }
  std::string Errors;
  std::string Warnings;
};

inline vtkSmartPointer<vtkDoubleArray> MatrixArray(const char* name, const std::vector<M16>& ms)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(16);
  a->SetNumberOfTuples(static_cast<vtkIdType>(ms.size()));
  for (std::size_t j = 0; j < ms.size(); ++j)
  {
    a->SetTypedTuple(static_cast<vtkIdType>(j), ms[j].data());
  }
  return a;
}

/// A skeleton polydata with JointName, JointParent, RestLocal and (optionally) PoseLocal.
inline vtkSmartPointer<vtkPolyData> MakeSkeleton(const Forest& f, bool withPose = true)
{
  auto s = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  // World transforms with memoisation (O(J), unlike the reference World()).
  const std::vector<M16>& local = withPose ? f.PoseLocal : f.RestLocal;
  std::vector<M16> world(f.Parents.size());
  std::vector<char> done(f.Parents.size(), 0);
  std::vector<int> path;
  for (std::size_t j = 0; j < f.Parents.size(); ++j)
  {
    for (int k = static_cast<int>(j); k >= 0 && !done[k]; k = f.Parents[k])
    {
      path.push_back(k);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it)
    {
      const int p = f.Parents[*it];
      world[*it] = p < 0 ? local[*it] : Multiply(world[p], local[*it]);
      done[*it] = 1;
    }
    path.clear();
  }
  vtkNew<vtkCellArray> lines;
  for (std::size_t j = 0; j < f.Parents.size(); ++j)
  {
    points->InsertNextPoint(world[j][3], world[j][7], world[j][11]);
    if (f.Parents[j] >= 0)
    {
      const vtkIdType l[2] = { f.Parents[j], static_cast<vtkIdType>(j) };
      lines->InsertNextCell(2, l);
    }
  }
  s->SetPoints(points);
  s->SetLines(lines);
  vtkNew<vtkStringArray> names;
  names->SetName("JointName");
  vtkNew<vtkIntArray> parents;
  parents->SetName("JointParent");
  for (std::size_t j = 0; j < f.Parents.size(); ++j)
  {
    names->InsertNextValue(f.Names[j]);
    parents->InsertNextValue(f.Parents[j]);
  }
  s->GetPointData()->AddArray(names);
  s->GetPointData()->AddArray(parents);
  s->GetPointData()->AddArray(MatrixArray("RestLocal", f.RestLocal));
  if (withPose)
  {
    s->GetPointData()->AddArray(MatrixArray("PoseLocal", f.PoseLocal));
  }
  return s;
}

/// Random mesh points in [-3,3]^3 with `sets` influence sets of 4 (JOINTS_s unsigned short /
/// unsigned char alternating, WEIGHTS_s float / double alternating), random weights.
inline vtkSmartPointer<vtkPolyData> MakeMesh(std::mt19937& rng,
  int vertices,
  int joints,
  int sets,
  bool floatPoints)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(floatPoints ? VTK_FLOAT : VTK_DOUBLE);
  std::uniform_real_distribution<double> u(-3, 3), w(0, 1);
  std::uniform_int_distribution<int> j(0, joints - 1);
  vtkNew<vtkCellArray> verts;
  for (int v = 0; v < vertices; ++v)
  {
    points->InsertNextPoint(u(rng), u(rng), u(rng));
    const vtkIdType id = v;
    verts->InsertNextCell(1, &id);
  }
  mesh->SetPoints(points);
  mesh->SetVerts(verts);
  for (int s = 0; s < sets; ++s)
  {
    vtkSmartPointer<vtkDataArray> ja;
    vtkSmartPointer<vtkDataArray> wa;
    if (s % 2 == 0)
    {
      ja = vtkSmartPointer<vtkUnsignedShortArray>::New();
      wa = vtkSmartPointer<vtkFloatArray>::New();
    }
    else
    {
      ja = joints <= 256
        ? vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkUnsignedCharArray>::New())
        : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkIntArray>::New());
      wa = vtkSmartPointer<vtkDoubleArray>::New();
    }
    ja->SetName(("JOINTS_" + std::to_string(s)).c_str());
    wa->SetName(("WEIGHTS_" + std::to_string(s)).c_str());
    ja->SetNumberOfComponents(4);
    wa->SetNumberOfComponents(4);
    ja->SetNumberOfTuples(vertices);
    wa->SetNumberOfTuples(vertices);
    for (int v = 0; v < vertices; ++v)
    {
      for (int k = 0; k < 4; ++k)
      {
        ja->SetComponent(v, k, j(rng));
        wa->SetComponent(v, k, w(rng));
      }
    }
    mesh->GetPointData()->AddArray(ja);
    mesh->GetPointData()->AddArray(wa);
  }
  return mesh;
}

/// Max over vertices of |p - reference| / max(|reference|, 1), the reference being the
/// independent double-precision skinning of `mesh` by forest `f`.
inline double MaxRelativeError(const Forest& f, vtkPointSet* mesh, vtkPointSet* skinned)
{
  const auto skinning = SkinningMatrices(f);
  vtkPointData* pd = mesh->GetPointData();
  int sets = 0;
  while (pd->GetArray(("JOINTS_" + std::to_string(sets)).c_str()))
  {
    ++sets;
  }
  double worst = 0;
  std::vector<int> joints(4 * sets);
  std::vector<double> weights(4 * sets);
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    for (int s = 0; s < sets; ++s)
    {
      vtkDataArray* ja = pd->GetArray(("JOINTS_" + std::to_string(s)).c_str());
      vtkDataArray* wa = pd->GetArray(("WEIGHTS_" + std::to_string(s)).c_str());
      for (int k = 0; k < 4; ++k)
      {
        joints[4 * s + k] = static_cast<int>(ja->GetComponent(v, k));
        weights[4 * s + k] = wa->GetComponent(v, k);
      }
    }
    double p[3], q[3];
    mesh->GetPoint(v, p);
    skinned->GetPoint(v, q);
    const auto r = SkinPoint(skinning, p, joints.data(), weights.data(), 4 * sets);
    const double norm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double err = std::sqrt((q[0] - r[0]) * (q[0] - r[0]) + (q[1] - r[1]) * (q[1] - r[1]) +
      (q[2] - r[2]) * (q[2] - r[2]));
    worst = std::max(worst, err / std::max(norm, 1.0));
  }
  return worst;
}

#define ARMATURE_CHECK(cond)                                                                       \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #cond << std::endl;           \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (false)

#define ARMATURE_CHECK_NEAR(a, b, tol)                                                             \
  do                                                                                               \
  {                                                                                                \
    const double _a = (a), _b = (b);                                                               \
    if (!(std::abs(_a - _b) <= (tol)))                                                             \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #a " = " << _a << ", expected " #b " = "    \
                << _b << " (tolerance " << (tol) << ")" << std::endl;                              \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (false)

} // namespace armature_test

#endif
