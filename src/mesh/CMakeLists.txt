# Mesh processing on the skin: capsule fitting now, OpenMesh-based work later.
add_library(untangle_mesh STATIC
  capsule_fit.cc)
target_link_libraries(untangle_mesh PUBLIC untangle_rig)
target_compile_options(untangle_mesh PRIVATE ${UNTANGLE_WARNINGS})
