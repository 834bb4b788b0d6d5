// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private bridge: the time a filter with several timed inputs publishes. Not wrapped.
#ifndef ArmatureTimeIO_h
#define ArmatureTimeIO_h

#include <vector>

class vtkAlgorithm;
class vtkInformation;
class vtkInformationVector;

namespace armature
{
namespace vtk
{

/// Publishes on `out` (TIME_STEPS, TIME_RANGE) the union of the time steps of `inputs` (null
/// entries skipped) and of `extraSteps`, and the hull of their ranges. An input with a range but
/// no steps (continuous time) makes the output continuous: no TIME_STEPS, only the range.
/// Nothing timed at all: both keys are removed. The executive copies time from port 0 only, so
/// every filter whose other inputs (or own keys) animate publishes the union itself.
void PublishTimeUnion(const std::vector<vtkInformation*>& inputs,
  const std::vector<double>& extraSteps,
  vtkInformation* out);

/// Asks `input` for the whole data (piece 0 of 1, no ghost levels) at the time requested of
/// `output` (its UPDATE_TIME_STEP, or none): what a filter whose inputs are skeletons or
/// targets, needed whole by every piece, requests of each of them.
void RequestWholeAtTime(vtkInformation* output, vtkInformation* input);

/// The same for every connection of the first `numberOfPorts` input ports: the pose, the
/// targets or the layers of one time step, solved together (a time filter in front of one
/// input shifts that input alone).
void RequestWholeAtTime(vtkInformation* output, vtkInformationVector** inputs, int numberOfPorts);

/// Updates output `port` of `source` at time `t` (what a writer sampling a pose over time
/// does). vtkAlgorithm::UpdateTimeStep asks port 0 only, so a source with several outputs
/// (vtkGLTFCharacterReader: mesh, skeleton) would keep its other ports at the time they were
/// last asked for. False when the update fails.
bool UpdatePortAtTime(vtkAlgorithm* source, int port, double t);

} // namespace vtk
} // namespace armature

#endif
