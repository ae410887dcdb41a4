// import_bvh: units, joints, capsules by proportion (or from a like-named character), the capsule
// skin and the keys; save_bvh_import: the generated character's glTF plus the take's channels.
#include "io/bvh_import.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "io/buffer_pack.h"
#include "io/write_parts.h"
#include "mesh/capsule_mesh.h"
#include "rig/body.h"
#include "rig/human_limits.h"

namespace untangle::io {

namespace {

struct Unit {
  const char* name;
  double metres;
};

// Tried in this order; the first that makes the skeleton a human height wins. Their height ranges
// do not overlap, so the order only matters for bodies outside kMin/kMaxHumanHeight.
const Unit kUnits[] = {
    {"metres", 1.0},
    {"feet", 0.3048},
    {"CMU units (inches / 0.45)", 0.0254 / 0.45},
    {"inches", 0.0254},
    {"centimetres", 0.01},
    {"millimetres", 0.001},
};

// Rest positions (file units) of every joint and End Site.
std::vector<Vec3> rest_points(const BvhTake& take) {
  std::vector<Vec3> joint(take.joints.size()), all;
  for (size_t j = 0; j < take.joints.size(); ++j) {
    const BvhJoint& b = take.joints[j];
    joint[j] = (b.parent >= 0 ? joint[b.parent] : Vec3::Zero()) + b.offset;
    all.push_back(joint[j]);
    if (b.has_end) all.push_back(joint[j] + b.end_offset);
  }
  return all;
}

double extent(const std::vector<Vec3>& points) {
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff();
}

Status choose_scale(const BvhTake& take, const BvhImportOptions& options, BvhImport& out) {
  const double height = extent(rest_points(take));
  if (!(height > 0.0)) return invalid_input(take.path + ": the skeleton has no extent (every OFFSET is zero)");
  if (options.scale > 0.0) {
    out.scale = options.scale;
    out.unit = "given by --scale";
  } else {
    out.scale = kTypicalHumanHeight / height;
    out.unit = "unknown; scaled to " + std::to_string(kTypicalHumanHeight).substr(0, 3) + " m";
    for (const Unit& u : kUnits)
      if (height * u.metres >= kMinHumanHeight && height * u.metres <= kMaxHumanHeight) {
        out.scale = u.metres;
        out.unit = u.name;
        break;
      }
    if (out.unit.rfind("unknown", 0) == 0)
      out.notes.push_back("the skeleton is " + std::to_string(height) +
                          " units tall in no unit that makes it a human height: scaled to 1.7 m (--scale sets it)");
  }
  out.height = height * out.scale;
  return Status::ok();
}

// Capsule radius (fraction of the body's height) of the segment a joint of `part` carries to a
// child of `child`, after the proportions of ../shared/bench/rig.glb (a 1.7 m body): a trunk
// 11 cm thick, limbs from 7 cm at the thigh to 4 cm at the wrist, a head 10 cm round.
double human_fraction(rig::BodyPart part, rig::BodyPart child) {
  using rig::BodyPart;
  const bool trunk = part == BodyPart::kPelvis || part == BodyPart::kSpine;
  if (trunk && (child == BodyPart::kThigh || child == BodyPart::kLink)) return 0.042;
  if (trunk && (child == BodyPart::kNeck || child == BodyPart::kHead)) return 0.035;
  if (trunk && (child == BodyPart::kClavicle || child == BodyPart::kUpperArm)) return 0.03;
  switch (part) {
    case BodyPart::kPelvis:
    case BodyPart::kSpine: return 0.065;
    case BodyPart::kNeck: return 0.035;
    case BodyPart::kHead: return 0.06;
    case BodyPart::kClavicle:
    case BodyPart::kUpperArm: return 0.03;
    case BodyPart::kForearm: return 0.026;
    case BodyPart::kHand: return 0.022;
    case BodyPart::kFinger: return 0.008;
    case BodyPart::kThigh: return 0.041;
    case BodyPart::kShin: return 0.036;
    case BodyPart::kFoot: return 0.03;
    case BodyPart::kToe: return 0.024;
    default: return -1.0;  // not recognised: by the bone's length
  }
}

// An unrecognised bone's capsule: a fifth of its length, within a finger's and a thigh's.
constexpr double kLengthFraction = 0.2;
constexpr double kMinFraction = 0.008, kMaxFraction = 0.042;

double proportional_radius(rig::BodyPart part, rig::BodyPart child, double length, double height) {
  const double f = human_fraction(part, child);
  if (f > 0.0) return f * height;
  return std::clamp(kLengthFraction * length, kMinFraction * height, kMaxFraction * height);
}

// Joints in metres with tips at the End Sites (radii still unset).
std::vector<rig::Joint> scaled_joints(const BvhTake& take, double scale) {
  std::vector<rig::Joint> joints;
  for (const BvhJoint& b : take.joints) {
    rig::Joint j;
    j.name = b.name;
    j.parent = b.parent;
    j.offset = b.offset * scale;
    if (b.has_end) j.tip = b.end_offset * scale;
    joints.push_back(j);
  }
  return joints;
}

// Radii from `like` where it has a joint of the same name, else by proportion.
void set_radii(const BvhImportOptions& options, BvhImport& out) {
  std::vector<rig::Joint>& joints = out.model.joints;
  const rig::Skeleton skeleton(joints, Eigen::Isometry3d::Identity());
  const rig::HumanoidLabels labels = rig::recognise_humanoid(skeleton);
  const bool human = !labels.scheme.empty();
  if (!human) out.notes.push_back("not a humanoid (" + labels.why_not + "): capsules sized by bone length");
  auto part = [&](int j) { return human ? labels.part[j] : rig::BodyPart::kOther; };
  for (size_t c = 0; c < joints.size(); ++c) {
    rig::Joint& joint = joints[c];
    const int like = options.like ? options.like->skeleton.find(joint.name) : -1;
    const rig::Joint* twin = like >= 0 ? &options.like->skeleton.joint(like) : nullptr;
    if (joint.parent >= 0) {
      if (twin && twin->radius >= 0.0) {
        joint.radius = twin->radius;
        ++out.radii_from_like;
      } else {
        joint.radius = proportional_radius(part(joint.parent), part(static_cast<int>(c)), joint.offset.norm(), out.height);
      }
      joint.radius *= options.radius_scale;
    }
    if (joint.tip.isZero()) continue;  // no End Site, or one on the joint itself
    joint.tip_radius = (twin && twin->tip_radius >= 0.0)
                           ? twin->tip_radius
                           : proportional_radius(part(static_cast<int>(c)), rig::BodyPart::kOther, joint.tip.norm(), out.height);
    joint.tip_radius *= options.radius_scale;
  }
}

}  // namespace

StatusOr<BvhImport> import_bvh(const BvhTake& take, const BvhImportOptions& options) {
  if (take.joints.empty() || take.frame_count < 1) return invalid_input(take.path + ": the take has no joints or no frames");
  BvhImport out;
  if (Status s = choose_scale(take, options, out); !s.is_ok()) return s;
  out.model.name = std::filesystem::path(take.path).stem().string();
  if (out.model.name.empty()) out.model.name = "Take";
  out.model.joints = scaled_joints(take, out.scale);
  set_radii(options, out);
  mesh::add_capsule_skin(out.model);
  if (out.model.skin.triangles.empty())
    return invalid_input(take.path + ": the skeleton's bones are all of zero length: there is no body to build");

  int moving_joints = 0;  // non-root joints with position channels
  for (size_t j = 1; j < take.joints.size(); ++j)
    if (take.joints[j].channels.size() == 6) ++moving_joints;
  if (moving_joints > 0)
    out.notes.push_back(std::to_string(moving_joints) +
                        " joints below the root have position channels: ignored, every bone keeps its OFFSET length");
  const int n = static_cast<int>(take.joints.size());
  out.keys.times.resize(take.frame_count);
  out.keys.rotation.assign(take.frame_count, std::vector<Quat>(n));
  out.root_translation.resize(take.frame_count);
  for (int f = 0; f < take.frame_count; ++f) {
    out.keys.times[f] = f * take.frame_time;
    for (int j = 0; j < n; ++j) out.keys.rotation[f][j] = bvh_local_rotation(take, f, j);
    out.root_translation[f] = bvh_local_translation(take, f, 0) * out.scale;
  }
  return out;
}

namespace {

// One accessor of float values (times, rotations xyzw, translations xyz) in a new view.
int float_accessor(tinygltf::Model& m, const std::vector<float>& values, int type, size_t count,
                   std::vector<double> min = {}, std::vector<double> max = {}) {
  const int view = append_view(m, values.data(), values.size() * sizeof(float));
  return append_float_accessor(m, view, type, count, std::move(min), std::move(max));
}

}  // namespace

Status save_bvh_import(const BvhImport& imported, const std::string& animation_name, const std::string& path,
                       Durability durability) {
  auto format = output_format(path);
  if (!format.is_ok()) return format.status();
  const rig::KeyedMotion& keys = imported.keys;
  const size_t frames = keys.times.size();
  if (frames == 0 || imported.root_translation.size() != frames) return invalid_input(path + ": the take has no frames");
  WriteStyle style;
  style.limit_extras = false;  // the loader gives recognised joints human limits, as for any rig without them
  style.generator = "untangle import-bvh";
  tinygltf::Model m;
  int first_joint = 0;
  if (Status s = build_character_gltf(imported.model, path, style, m, &first_joint); !s.is_ok()) return s;

  std::vector<float> times(frames);
  for (size_t k = 0; k < frames; ++k) {
    times[k] = static_cast<float>(keys.times[k]);
    if (k > 0 && !(times[k] > times[k - 1])) return invalid_input(path + ": the take is too long for its frame time (key times collide in float)");
  }
  tinygltf::Animation anim;
  anim.name = animation_name;
  const int time_accessor = float_accessor(m, times, TINYGLTF_TYPE_SCALAR, frames, {times.front()}, {times.back()});
  std::vector<float> values(4 * frames);
  for (size_t j = 0; j < imported.model.joints.size(); ++j) {
    Quat previous = Quat::Identity();
    for (size_t k = 0; k < frames; ++k) {
      Quat q = keys.rotation[k][j];
      if (k > 0 && previous.coeffs().dot(q.coeffs()) < 0.0) q.coeffs() *= -1.0;  // every interval the short way
      previous = q;
      for (int c = 0; c < 4; ++c) values[4 * k + c] = static_cast<float>(q.coeffs()[c]);  // Eigen stores x, y, z, w
    }
    add_channel(anim, time_accessor, float_accessor(m, values, TINYGLTF_TYPE_VEC4, frames), "LINEAR",
                first_joint + static_cast<int>(j), "rotation");
  }
  std::vector<float> root(3 * frames);
  for (size_t k = 0; k < frames; ++k)
    for (int c = 0; c < 3; ++c) root[3 * k + c] = static_cast<float>(imported.root_translation[k][c]);
  add_channel(anim, time_accessor, float_accessor(m, root, TINYGLTF_TYPE_VEC3, frames), "LINEAR", first_joint, "translation");
  m.animations.push_back(std::move(anim));
  return serialize_and_write(m, *format, path, path, durability);
}

bool has_bvh_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".bvh";
}

StatusOr<Character> load_bvh_character(const std::string& path, const std::vector<LimitOverride>& limits,
                                       const LoadLimits& bounds, const LoadParts& parts) {
  auto take = read_bvh(path);
  if (!take.is_ok()) return take.status();
  auto imported = import_bvh(*take, {});
  if (!imported.is_ok()) return imported.status();
  std::error_code error;
  const std::filesystem::path dir = std::filesystem::temp_directory_path(error);
  if (error) return io_error(path + ": no temporary directory to import the take into (" + error.message() + ")");
  static std::atomic<int> serial{0};  // two takes of one name opened by one process do not collide
  const std::string temp = (dir / ("untangle-bvh-" + std::to_string(::getpid()) + "-" + std::to_string(serial++) + "-" +
                                   std::filesystem::path(path).stem().string() + ".glb")).string();
  const std::string animation = imported->model.name;
  Status saved = save_bvh_import(*imported, animation, temp);
  if (!saved.is_ok()) return saved;
  auto character = load_character(temp, limits, bounds, parts);
  std::filesystem::remove(temp, error);
  if (!character.is_ok()) return character.status();
  character->path = path;  // messages name the take, not the temporary file
  character->notes.insert(character->notes.begin(), "imported from the BVH take " + path + " (" + imported->unit + ")");
  for (const std::string& note : imported->notes) character->notes.push_back(note);
  return character;
}

}  // namespace untangle::io
