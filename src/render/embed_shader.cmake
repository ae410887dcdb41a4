# Turns one shader file into a C++ header holding it as a string constant, so the binary needs
# no shader files at run time. Run as: cmake -DINPUT=a.vert -DOUTPUT=a_vert.h -DNAME=kAVert -P this.
file(READ "${INPUT}" source)
# A raw string literal keeps the GLSL readable in the generated header; the delimiter is one
# no shader will contain.
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by embed_shader.cmake: edit the shader, not this file.\n"
  "#pragma once\n"
  "namespace untangle::render::shaders {\n"
  "inline constexpr char ${NAME}[] = R\"untangle_glsl(${source})untangle_glsl\";\n"
  "}  // namespace untangle::render::shaders\n")
# Only touch the header when the shader changed, so an unrelated rebuild recompiles nothing.
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
