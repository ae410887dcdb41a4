// untangle-cli make-character: generates the default character (mesh/default_character.h).
#include <sstream>

#include "cli/mesh_commands.h"
#include "cli/report.h"
#include "io/character_write.h"
#include "mesh/default_character.h"

namespace untangle::cli {

int run_make_character(const Options& options) {
  if (!options.inputs.empty() || options.output.empty())
    return report_error(invalid_input("make-character takes no file, only -o FILE; see untangle-cli --help"), options.json);
  mesh::DefaultCharacterReport made;
  mesh::CharacterShape shape;
  shape.fingers = options.fingers;
  const mesh::CharacterModel model = mesh::make_default_character(&made, shape);
  if (Status s = io::save_character_model(model, options.output, {}, kOutputDurability); !s.is_ok()) return report_error(s, options.json);
  Summary s;
  s.set("command", std::string("make-character"));
  s.set("ok", true);
  s.set("joints", static_cast<int>(model.joints.size()));
  s.set("vertices", static_cast<int>(model.skin.positions.size()));
  s.set("triangles", static_cast<int>(model.skin.triangles.size()));
  s.set("contour_triangles", made.contour_triangles);
  s.set("dropped_faces", made.skinning.dropped_faces);
  s.set("fingers", options.fingers);
  std::ostringstream human;
  human << options.output << ": " << model.joints.size() << " joints, " << model.skin.positions.size() << " vertices, "
        << model.skin.triangles.size() << " triangles (contoured " << made.contour_triangles << ", decimated; "
        << made.skinning.dropped_faces << " faces dropped in cleanup)";
  return report(s, human.str(), options.json, kExitOk);
}

}  // namespace untangle::cli
