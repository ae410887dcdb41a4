// untangle-render-shot POSE.glb out.png [--size WxH] [--last]: the character's capsules at its pose
// (or, with --last, at the last key of its first animation),
// headless (OSMesa), as a PNG. The seed of `untangle --headless --screenshot`.
#include <cstdio>
#include <cstring>
#include <string>

#include "io/character.h"
#include "render/osmesa_context.h"
#include "render/png_write.h"
#include "render/scene_renderer.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"

namespace {

int usage() {
  std::fprintf(stderr, "usage: untangle-render-shot POSE.glb out.png [--size WxH] [--last]\n");
  return 2;
}

int fail(const untangle::Status& status) {
  std::fprintf(stderr, "untangle-render-shot: %s\n", status.message().c_str());
  return status.code() == untangle::StatusCode::kInternal ? 3 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace untangle;
  std::string input, output;
  int width = 800, height = 800;
  bool last_key = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--size" && i + 1 < argc) {
      char tail = 0;
      if (std::sscanf(argv[++i], "%dx%d%c", &width, &height, &tail) != 2 || width <= 0 || height <= 0) {
        std::fprintf(stderr, "untangle-render-shot: --size wants WxH, such as 1280x720, not '%s'.\n", argv[i]);
        return 2;
      }
    } else if (arg == "--last") {
      last_key = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage();
    } else if (input.empty()) {
      input = arg;
    } else if (output.empty()) {
      output = arg;
    } else {
      return usage();
    }
  }
  if (input.empty() || output.empty()) return usage();

  StatusOr<io::Character> character = io::load_character(input);
  if (!character.is_ok()) return fail(character.status());
  const rig::Body body = rig::build_body(character->skeleton);
  VecX pose = character->pose;
  if (last_key) {
    if (character->animations.empty()) return fail(invalid_input(input + ": --last needs an animation; it has none"));
    const std::vector<Quat>& key = character->animations.back().keys.rotation.back();  // the newest animation
    for (int j = 0; j < character->skeleton.joint_count(); ++j)
      pose.segment<3>(3 * j) = rig::coordinates_from_local_rotation(character->skeleton.joint(j), key[j]);
  }
  rig::JointFrames frames;
  rig::forward_kinematics(character->skeleton, pose, frames);

  auto context = render::OsmesaContext::create(width, height);
  if (!context.is_ok()) return fail(context.status());
  render::GlApi gl;
  Status loaded = render::load_gl_api(&render::OsmesaContext::get_proc, gl);
  if (!loaded.is_ok()) return fail(loaded);
  auto renderer = render::SceneRenderer::create(gl);
  if (!renderer.is_ok()) return fail(renderer.status());

  // A three-quarter view from slightly above: the front and one side at once.
  const render::OrbitCamera camera = render::frame_body(body, frames, 30.0 * kDegToRad, 12.0 * kDegToRad);
  render::SceneStyle style;
  style.floor_height = render::lowest_point(body, frames);
  Status drawn = (*renderer)->draw(body, frames, camera, style, width, height);
  if (!drawn.is_ok()) return fail(drawn);
  Status written = render::png_write(output, width, height, (*context)->read_rgba());
  if (!written.is_ok()) return fail(written);
  return 0;
}
