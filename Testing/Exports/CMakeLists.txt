# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# The libraries export their vtk*.h classes and the marked bridge functions, nothing of the
# core (hidden visibility, see the top-level CMakeLists.txt): the Filters library at most 50
# symbols mentioning `armature::`, the Rendering library no armature:: function at all (it
# compiles the core in and calls the Filters bridge).
if(NOT BUILD_SHARED_LIBS)
  return()
endif()
function(armature_add_export_test module maximum)
  if(NOT TARGET ${module})
    return()
  endif()
  string(REGEX REPLACE "^Armature::" "" name "${module}")
  add_test(NAME Armature.Exports.${name}
    COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DLIBRARY=$<TARGET_FILE:${module}>"
      "-DMAXIMUM=${maximum}" ${ARGN} -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckExports.cmake")
  set_tests_properties(Armature.Exports.${name} PROPERTIES
    SKIP_REGULAR_EXPRESSION "exports: skipped")
endfunction()
armature_add_export_test(Armature::Filters 50)
armature_add_export_test(Armature::Rendering 50 -DMAXIMUM_OWN=0)
