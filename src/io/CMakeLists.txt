# tinygltf from its header (tinygltf_library.cc), unless the fuzz build brought its instrumented one.
# The NO_STB definitions are PUBLIC: every file that includes tiny_gltf.h must see the same class.
if(NOT TARGET TinyGLTF::TinyGLTF)
  add_library(untangle_tinygltf STATIC tinygltf_library.cc)
  target_include_directories(untangle_tinygltf SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR})
  target_compile_definitions(untangle_tinygltf PUBLIC TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
  target_link_libraries(untangle_tinygltf PUBLIC nlohmann_json::nlohmann_json)
  add_library(TinyGLTF::TinyGLTF ALIAS untangle_tinygltf)
endif()

# glTF in and out. tinygltf and nlohmann-json stay PRIVATE: no header outside io sees them
# (document.h, accessor.h, node_transform.h, references.h, buffer_pack.h, read_parts.h and write_parts.h are private
# to io).
add_library(untangle_io STATIC
  accessor.cc
  accessor_uses.cc
  animation_read.cc
  animation_write.cc
  atomic_file.cc
  buffer_pack.cc
  bvh_import.cc
  bvh_read.cc
  character_read.cc
  character_write.cc
  document_read.cc
  extras_json.cc
  gltf_write.cc
  json_scan.cc
  limits_file.cc
  match_pose.cc
  node_transform.cc
  references.cc
  skeleton_read.cc
  skin_read.cc
  written_json.cc)
target_link_libraries(untangle_io
  PUBLIC untangle_rig untangle_mesh
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
target_compile_options(untangle_io PRIVATE ${UNTANGLE_WARNINGS})
