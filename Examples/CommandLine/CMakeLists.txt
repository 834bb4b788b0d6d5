# The `armature` command-line tool: info, skin (and later pose, ik, render).
add_executable(armature
  armature.cxx
  ArmatureCommands.cxx
  ArmatureCLIUtilities.cxx
  )
target_link_libraries(armature PRIVATE
  Armature::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML)
install(TARGETS armature RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
