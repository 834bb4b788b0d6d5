# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# cmake -P driver of Armature.Downstream.FindPackage (see CMakeLists.txt for the arguments).
foreach(var ARMATURE_BUILD_DIR PROJECT_DIR WORK_DIR CMAKE_DESTINATION HEADERS_DESTINATION
    DOC_DESTINATION)
  if(NOT ${var})
    message(FATAL_ERROR "downstream: ${var} not given")
  endif()
endforeach()
if(NOT ARMATURE_CONFIG)
  set(ARMATURE_CONFIG Release)
endif()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "downstream: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# 1. Install the modules, headers, CMake package and Python package into a fresh prefix.
foreach(component runtime development python)
  run("cmake --install --component ${component}"
    "${CMAKE_COMMAND}" --install "${ARMATURE_BUILD_DIR}" --prefix "${prefix}"
    --config "${ARMATURE_CONFIG}" --component "${component}")
endforeach()
foreach(file
    "${CMAKE_DESTINATION}/ArmatureConfig.cmake"
    "${CMAKE_DESTINATION}/ArmatureConfigVersion.cmake"
    "${CMAKE_DESTINATION}/Armature-targets.cmake"
    "${CMAKE_DESTINATION}/Armature-vtk-module-properties.cmake"
    "${HEADERS_DESTINATION}/vtkSkinningFilter.h"
    "${HEADERS_DESTINATION}/vtkArmatureFiltersModule.h"
    "${DOC_DESTINATION}/LICENSE")
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "downstream: the install lacks ${file}")
  endif()
endforeach()
# The VTK-free core is compiled into the module library: the export must not name it, and
# the installed headers must not need GLM.
file(GLOB targets_files "${prefix}/${CMAKE_DESTINATION}/Armature-targets*.cmake")
foreach(f IN LISTS targets_files)
  file(READ "${f}" content)
  if(content MATCHES "ArmatureCore|glm::")
    message(FATAL_ERROR "downstream: ${f} references ArmatureCore or GLM")
  endif()
  if(content MATCHES "${ARMATURE_BUILD_DIR}")
    message(FATAL_ERROR "downstream: ${f} references the build tree")
  endif()
endforeach()
file(GLOB headers "${prefix}/${HEADERS_DESTINATION}/*.h")
foreach(h IN LISTS headers)
  file(STRINGS "${h}" glm_includes REGEX "#include [<\"]glm/")
  if(glm_includes)
    message(FATAL_ERROR "downstream: installed header ${h} includes GLM")
  endif()
endforeach()

# 2. Configure and build the downstream project against the install only.
set(generator_args "")
if(GENERATOR)
  set(generator_args -G "${GENERATOR}")
endif()
run("configure the downstream project"
  "${CMAKE_COMMAND}" -S "${PROJECT_DIR}" -B "${build}" ${generator_args}
  "-DCMAKE_BUILD_TYPE=${ARMATURE_CONFIG}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF")
message("${run_output}")
if(NOT run_output MATCHES "Armature_DIR=${prefix}/")
  message(FATAL_ERROR "downstream: find_package(Armature) did not use the install in ${prefix}")
endif()
run("build the downstream project"
  "${CMAKE_COMMAND}" --build "${build}" --config "${ARMATURE_CONFIG}")

# 3. Run it.
find_program(exe skin_arm_downstream PATHS "${build}" "${build}/${ARMATURE_CONFIG}" NO_DEFAULT_PATH)
if(NOT exe)
  message(FATAL_ERROR "downstream: skin_arm_downstream was not built")
endif()
run("run skin_arm_downstream" "${exe}")
message("${run_output}")
if(NOT run_output MATCHES "downstream skinning ok")
  message(FATAL_ERROR "downstream: wrong skinning result")
endif()

# 4. The installed Python package imports with the system's vtkmodules, from the prefix.
if(PYTHON)
  set(site "${prefix}/${PYTHON_DESTINATION}")
  run("import the installed armature package"
    "${CMAKE_COMMAND}" -E env "PYTHONPATH=${site}"
    "${PYTHON}" -c "
import armature, os, sys
where = os.path.realpath(armature.__file__)
assert where.startswith(os.path.realpath(sys.argv[1])), where
arm = armature.vtkSkeletonBuilder()
arm.AddJoint('root', None, 0, 0, 0)
arm.AddJoint('tip', 'root', 2, 0, 0)
arm.Update()
assert arm.GetOutput().GetNumberOfPoints() == 2
print('installed python package ok:', where)
" "${prefix}")
  message("${run_output}")
endif()
message("downstream: all checks passed")
