// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private helper of the writers (vtkGLTFCharacterWriter, vtkBVHWriter): files written whole or
// not at all. Each file goes to a temporary file beside its destination (same folder, so the
// same file system) and is renamed over the destination only when every file of the call is
// complete; a failure removes the temporary files and leaves the destinations as they were.
#ifndef ArmatureFileIO_h
#define ArmatureFileIO_h

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace armature
{
namespace vtk
{

/// A file's bytes: pieces written one after the other.
using FilePieces = std::vector<std::pair<const char*, std::size_t>>;

/// The suffix of the temporary files ("<path>.armature-tmp").
extern const char* const TemporarySuffix;

/// Writes each (path, pieces) of `files`, renaming them in order once all are written.
/// Returns "" or a message naming the file: its folder does not exist, it cannot be created
/// or written (the system's reason), or it cannot be replaced.
std::string WriteFilesReplacing(const std::vector<std::pair<std::string, FilePieces>>& files);

/// Produces a file's bytes into `out` as it goes (a writer that streams instead of holding the
/// whole file); returns "" or a message (the stream's failure is checked by the caller).
using FileProducer = std::function<std::string(std::ostream& out)>;

/// The same for files whose bytes are produced while they are written: each producer runs on
/// its temporary file, and the files are renamed in order once all are complete.
std::string WriteFilesStreaming(const std::vector<std::pair<std::string, FileProducer>>& files);

} // namespace vtk
} // namespace armature

#endif
