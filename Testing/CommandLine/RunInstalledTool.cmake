# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# cmake -P driver of Armature.CLI.Installed: installs the build's runtime and Python
# components into a fresh prefix and runs what was installed as a user would, with no
# LD_LIBRARY_PATH (the RPATH finds the libraries): `armature info` on the bundled character,
# `armature render` of it (with a display) from the prefix's own share/, and (with PYTHON)
# `import armature` from the prefix.
foreach(var BUILD_DIR WORK_DIR BINDIR DATADIR)
  if(NOT ${var})
    message(FATAL_ERROR "installed: ${var} not given")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

function(run what)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "installed: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(components runtime)
if(PYTHON)
  list(APPEND components python)
endif()
foreach(component IN LISTS components)
  run("cmake --install --component ${component}" "${CMAKE_COMMAND}" --install "${BUILD_DIR}"
    --prefix "${prefix}" --config "${CONFIG}" --component "${component}")
endforeach()

# The tool, on the character installed with it.
set(tool "${prefix}/${BINDIR}/armature")
set(character "${prefix}/${DATADIR}/armature/RiggedFigure.gltf")
foreach(file "${tool}" "${character}" "${prefix}/${DATADIR}/armature/RiggedFigure.LICENSE.md")
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "installed: the install lacks ${file}")
  endif()
endforeach()
run("the installed armature info" "${tool}" info "${character}")
if(NOT run_output MATCHES "glTF character, [0-9]+ joints")
  message(FATAL_ERROR "installed: unexpected output of armature info:\n${run_output}")
endif()
message("${run_output}")
run("the installed armature --help" "${tool}" --help)

# No FILE: the character installed next to the tool, found relative to it.
if(DEFINED ENV{DISPLAY} AND NOT "$ENV{DISPLAY}" STREQUAL "")
  run("the installed armature render" "${tool}" render --size 64x48 -o "${WORK_DIR}/installed.png")
  if(NOT run_output MATCHES "the bundled character ${character}")
    message(FATAL_ERROR "installed: armature render did not use ${character}:\n${run_output}")
  endif()
  message("${run_output}")
endif()

# The installed Python package, imported from the prefix by the system's interpreter.
if(PYTHON)
  set(site "${prefix}/${PYTHON_DESTINATION}")
  run("import the installed armature package"
    "PYTHONPATH=${site}" "${PYTHON}" -c "
import armature, os, sys
where = os.path.realpath(armature.__file__)
assert where.startswith(os.path.realpath(sys.argv[1])), where
arm = armature.vtkSkeletonBuilder()
arm.AddJoint('root', None, 0, 0, 0)
arm.Update()
assert arm.GetOutput().GetNumberOfPoints() == 1
print('installed python package ok:', where)
" "${prefix}")
  message("${run_output}")
endif()
message("installed: all checks passed")
