# End-to-end tests of the `armature` tool: files in, files out, exit codes and messages.
add_executable(TestArmatureCLI TestArmatureCLI.cxx)
target_link_libraries(TestArmatureCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.SkinAndInfo
  COMMAND TestArmatureCLI $<TARGET_FILE:armature> "${CMAKE_CURRENT_BINARY_DIR}/cli-temp")
