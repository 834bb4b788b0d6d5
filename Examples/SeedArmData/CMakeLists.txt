# armature-seed-arm: writes the seed chapter's arm (skeleton with a clip, skinned tube mesh)
# as .vtp files, the bundled input of the README's quick start.
add_executable(armature-seed-arm MakeSeedArm.cxx)
target_link_libraries(armature-seed-arm PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
install(TARGETS armature-seed-arm RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
