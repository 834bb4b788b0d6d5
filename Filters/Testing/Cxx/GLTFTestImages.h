// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// What the glTF image and material tests share: a test pattern, its PNG bytes, and a
// pixel-for-pixel comparison of two images.
#ifndef GLTFTestImages_h
#define GLTFTestImages_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <iostream>
#include <string>

namespace gltf_test
{

/// A w x h image with `components` channels whose values are a function of the pixel.
inline vtkSmartPointer<vtkImageData> Pattern(int w, int h, int components, int seed)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int i = 0; i < w * h * components; ++i)
  {
    p[i] = static_cast<unsigned char>((37 * i + 11 * seed) % 251);
  }
  return image;
}

/// `image` encoded by vtkPNGWriter, as bytes.
inline std::string PNGBytes(vtkImageData* image)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
    static_cast<std::size_t>(bytes->GetNumberOfTuples()));
}

/// Whether both images exist and hold the same size, components and values (says why not).
inline bool SameImage(vtkImageData* a, vtkImageData* b)
{
  if (!a || !b)
  {
    std::cerr << "an image is missing\n";
    return false;
  }
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  if (da[0] != db[0] || da[1] != db[1] || !sa || !sb ||
    sa->GetNumberOfComponents() != sb->GetNumberOfComponents() ||
    sa->GetNumberOfTuples() != sb->GetNumberOfTuples())
  {
    std::cerr << "images differ in size or components\n";
    return false;
  }
  for (vtkIdType i = 0; i < sa->GetNumberOfValues(); ++i)
  {
    if (sa->GetVariantValue(i) != sb->GetVariantValue(i))
    {
      std::cerr << "images differ at value " << i << "\n";
      return false;
    }
  }
  return true;
}

} // namespace gltf_test

#endif
