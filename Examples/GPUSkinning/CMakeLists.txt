# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# GPU skinning benchmark: frames per second, vtkSkinningFilter versus vtkSkinnedPolyDataMapper.
add_executable(armature-gpu-skinning-bench ArmatureGPUSkinningBench.cxx)
target_include_directories(armature-gpu-skinning-bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Common")
target_link_libraries(armature-gpu-skinning-bench PRIVATE
  Armature::Filters Armature::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::RenderingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS armature-gpu-skinning-bench MODULES VTK::RenderingOpenGL2)
install(TARGETS armature-gpu-skinning-bench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(BUILD_TESTING)
  # Smoke test (needs a display: ctest under xvfb-run): both paths run and report; never timing.
  add_test(NAME Example.GPUSkinningBench COMMAND armature-gpu-skinning-bench --quick)
  set_tests_properties(Example.GPUSkinningBench PROPERTIES
    PASS_REGULAR_EXPRESSION "CPU vtkSkinningFilter: 3 frames .* fps.*GPU vtkSkinnedPolyDataMapper: 3 frames .* fps.*CPU crowd vtkSkinningFilter \\(16 characters\\): 3 frames .* fps.*GPU crowd vtkSkinnedPolyDataMapper \\(16 characters\\): 3 frames .* fps")
endif()
