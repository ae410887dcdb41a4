# The light half of mesh: capsule fitting from a skin, capsule skins, the character model. Plain
# Eigen, no OpenMesh or VTK: io reads characters through it, so every command that loads a file
# links it, and the solve and inspect commands of untangle-cli must start without mesh libraries.
add_library(untangle_mesh STATIC
  capsule_fit.cc
  capsule_fit_area.cc
  capsule_mesh.cc
  character_model.cc
  skin_weld.cc)
target_link_libraries(untangle_mesh PUBLIC untangle_rig)
target_compile_options(untangle_mesh PRIVATE ${UNTANGLE_WARNINGS})

# The fuzz build reads characters, it never generates them: no VTK.
if(UNTANGLE_FUZZ)
  return()
endif()

# Character generation: the VTK body surface and the OpenMesh skinning, each kept in one .cc file
# (both are slow to compile); linked only by what generates characters (the CLI and its tests).
add_library(untangle_mesh_gen STATIC
  body_surface.cc
  default_character.cc
  humanoid.cc
  skin_weights.cc
  vtk_export.cc)
target_link_libraries(untangle_mesh_gen
  PUBLIC untangle_rig
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::ImagingHybrid VTK::FiltersCore VTK::IOXML OpenMeshCore)
target_compile_options(untangle_mesh_gen PRIVATE ${UNTANGLE_WARNINGS})
vtk_module_autoinit(TARGETS untangle_mesh_gen MODULES VTK::CommonCore VTK::CommonDataModel VTK::ImagingHybrid
                    VTK::FiltersCore VTK::IOXML)
