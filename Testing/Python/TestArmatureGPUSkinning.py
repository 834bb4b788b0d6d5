# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkSkinnedPolyDataMapper from Python: a tube along x bent 90 degrees at x = 4 by a two-joint
skeleton, skinned by dual quaternions on the GPU and by vtkSkinningFilter on the CPU, rendered
off screen in one window (needs a display: ctest under xvfb-run). Asserts the two pictures agree
within vtkRegressionTestImage's threshold, differ from the bind pose, and that the mapper used
uniforms for its 2 joints and uploaded the mesh once."""
import math
import sys

import armature
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints, vtkUnsignedShortArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factory)

RINGS, SIDES = 33, 24


def tube():
    points, normals = vtkPoints(), vtkFloatArray()
    normals.SetName("Normals")
    normals.SetNumberOfComponents(3)
    joints, weights = vtkUnsignedShortArray(), vtkFloatArray()
    joints.SetName("JOINTS_0")
    joints.SetNumberOfComponents(4)
    weights.SetName("WEIGHTS_0")
    weights.SetNumberOfComponents(4)
    polys = vtkCellArray()
    for r in range(RINGS):
        x = 0.25 * r
        b = min(1.0, max(0.0, (x - 3.0) / 2.0))
        for s in range(SIDES):
            a = 2 * math.pi * s / SIDES
            points.InsertNextPoint(x, 0.6 * math.cos(a), 0.6 * math.sin(a))
            normals.InsertNextTuple3(0, math.cos(a), math.sin(a))
            joints.InsertNextTuple4(0, 1, 0, 0)
            weights.InsertNextTuple4(1 - b, b, 0, 0)
            if r + 1 < RINGS:
                p0, p1 = r * SIDES + s, r * SIDES + (s + 1) % SIDES
                polys.InsertNextCell(4, (p0, p1, p1 + SIDES, p0 + SIDES))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    mesh.GetPointData().SetNormals(normals)
    mesh.GetPointData().AddArray(joints)
    mesh.GetPointData().AddArray(weights)
    return mesh


def image(window):
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    out = grab.GetOutput().NewInstance()
    out.DeepCopy(grab.GetOutput())
    return out


def error(a, b):
    difference = vtkImageDifference()
    difference.SetInputData(a)
    difference.SetImageData(b)
    difference.Update()
    return difference.GetThresholdedError()


def main():
    skeleton = armature.vtkSkeletonBuilder()
    skeleton.AddJoint("upper_arm", None, 0, 0, 0)
    skeleton.AddJoint("forearm", "upper_arm", 4, 0, 0)
    skeleton.SetJointRotation("forearm", 90, 0, 0, 1)
    mesh = tube()

    skinning = armature.vtkSkinningFilter()
    skinning.SetInputData(mesh)
    skinning.SetSkeletonConnection(skeleton.GetOutputPort())
    skinning.SetMethodToDualQuaternion()
    cpu_mapper = vtkPolyDataMapper()
    cpu_mapper.SetInputConnection(skinning.GetOutputPort())
    gpu_mapper = armature.vtkSkinnedPolyDataMapper()
    gpu_mapper.SetInputData(mesh)
    gpu_mapper.SetSkeletonConnection(skeleton.GetOutputPort())
    gpu_mapper.SetMethodToDualQuaternion()
    cpu, gpu = vtkActor(), vtkActor()
    cpu.SetMapper(cpu_mapper)
    gpu.SetMapper(gpu_mapper)
    cpu.GetProperty().SetColor(0.95, 0.75, 0.6)
    gpu.SetProperty(cpu.GetProperty())

    renderer = vtkRenderer()
    renderer.SetBackground(0.18, 0.2, 0.24)
    renderer.AddActor(cpu)
    renderer.AddActor(gpu)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(240, 240)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(3, 2, 0)
    camera.SetPosition(3, 2, 20)
    renderer.ResetCameraClippingRange(-2, 8, -2, 8, -2, 2)

    gpu.SetVisibility(0)
    cpu_image = image(window)
    cpu.SetVisibility(0)
    gpu.SetVisibility(1)
    gpu_image = image(window)
    skeleton.SetJointRotation("forearm", 0, 0, 0, 1)
    rest_image = image(window)

    e, rest = error(gpu_image, cpu_image), error(gpu_image, rest_image)
    print("GPU versus CPU image error %g, posed versus rest %g; %d joints, storage %d, "
          "%d mesh upload(s)" % (e, rest, gpu_mapper.GetNumberOfJoints(),
                                 gpu_mapper.GetPaletteStorageInUse(),
                                 gpu_mapper.GetNumberOfMeshUploads()))
    ok = (e <= 0.15 and rest > 0.15 and gpu_mapper.GetNumberOfJoints() == 2
          and gpu_mapper.GetPaletteStorageInUse() == armature.vtkSkinnedPolyDataMapper.UNIFORMS
          and gpu_mapper.GetNumberOfMeshUploads() == 1)
    print("ok" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
