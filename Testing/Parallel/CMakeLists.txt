# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Pieces and MPI. TestSkinningPieces needs VTK's FiltersParallel and IOParallelXML (to write
# and read a partitioned mesh); TestSkinningMPI also needs ParallelMPI (vtkMPIController)
# and mpiexec, and runs with 2 ranks. Both are skipped, with a message, when VTK lacks them.
if(NOT (TARGET VTK::FiltersParallel AND VTK_FiltersParallel_FOUND AND
        TARGET VTK::IOParallelXML AND VTK_IOParallelXML_FOUND))
  message(STATUS "Armature: VTK has no FiltersParallel/IOParallelXML: piece tests skipped")
  return()
endif()

add_executable(TestSkinningPieces TestSkinningPieces.cxx)
target_link_libraries(TestSkinningPieces PRIVATE
  Armature::Filters VTK::FiltersParallel VTK::IOParallelXML VTK::IOXML VTK::CommonExecutionModel)
add_test(NAME Armature.Parallel.Pieces
  COMMAND TestSkinningPieces "${CMAKE_CURRENT_BINARY_DIR}/pieces-temp"
          "${PROJECT_SOURCE_DIR}/Testing/Data/walk.bvh")
set_tests_properties(Armature.Parallel.Pieces PROPERTIES TIMEOUT 120)

find_program(ARMATURE_MPIEXEC NAMES mpiexec mpirun DOC "MPI launcher for the MPI tests")
if(NOT (TARGET VTK::ParallelMPI AND VTK_ParallelMPI_FOUND AND ARMATURE_MPIEXEC))
  message(STATUS "Armature: no VTK::ParallelMPI or mpiexec: MPI test skipped")
  return()
endif()
# Open MPI refuses to run as root (CI does) and to start more ranks than cores without these.
set(ARMATURE_MPIEXEC_FLAGS "" CACHE STRING "Extra mpiexec flags for the MPI tests")
execute_process(COMMAND "${ARMATURE_MPIEXEC}" --version
  OUTPUT_VARIABLE _armature_mpi_version ERROR_QUIET)
set(_armature_mpi_flags ${ARMATURE_MPIEXEC_FLAGS})
if(_armature_mpi_version MATCHES "Open MPI|OpenRTE")
  list(APPEND _armature_mpi_flags --allow-run-as-root --oversubscribe)
endif()
set(ARMATURE_MPIEXEC_PREFIX "${ARMATURE_MPIEXEC};${_armature_mpi_flags}" CACHE INTERNAL "")

add_executable(TestSkinningMPI TestSkinningMPI.cxx)
target_link_libraries(TestSkinningMPI PRIVATE
  Armature::Filters VTK::ParallelMPI VTK::ParallelCore VTK::FiltersParallel VTK::IOParallelXML
  VTK::IOXML)
add_test(NAME Armature.Parallel.MPI
  COMMAND ${ARMATURE_MPIEXEC} ${_armature_mpi_flags} -n 2
          $<TARGET_FILE:TestSkinningMPI> "${CMAKE_CURRENT_BINARY_DIR}/mpi-temp")
set_tests_properties(Armature.Parallel.MPI PROPERTIES
  TIMEOUT 180
  PASS_REGULAR_EXPRESSION "all checks passed on every rank"
  # Open MPI's own allocations are reported by LeakSanitizer: not run in sanitizer builds.
  LABELS nosanitizer
  # Each rank already runs SMP threads; keep the two ranks on the machine's two cores.
  PROCESSORS 2)
