// Clip repair (solver/repair.h): a clip in which limbs pass through each other comes back
// intersection-free at every instant, changed only around its problem spans, with planted feet held.
#include "solver/repair.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "solver/certify.h"
#include "solver/clip_smoothness.h"
#include "solver/energy.h"
#include "solver/pose_drag.h"
#include "solver/repair_keys.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

constexpr double kFps = 30.0;
// Rounding room on "no sharper corner than the clip's" (the measure is a maximum over samples).
constexpr double kCornerSlack = 1e-3;
// How far repair's back-and-forth may stray above the clip's where pushing out left it rough.
constexpr double kHitchSlack = 1.25;

struct Fixture {
  rig::Skeleton skeleton = testing::make_humanoid();
  rig::Body body = rig::build_body(skeleton);
};

// A pass-through drag of `joint` to `target` from the rest pose (penetrations are the point).
VecX pushed(const Fixture& f, const std::string& joint, const Vec3& target) {
  DragOptions options;
  options.collision_aware = false;
  options.iterations = 200;
  return PoseDragger(f.skeleton, f.body).drag(rig::rest_pose(f.skeleton), f.skeleton.find(joint), target, {}, options).pose;
}

// A clip that rests, eases into `through` over `ramp` keys, holds it (with a slight sway) for `hold`
// keys, eases back and rests again: the limb passes through for the hold and part of both ramps.
rig::KeyedMotion through_clip(const Fixture& f, const VecX& through, int rest = 8, int ramp = 8, int hold = 20) {
  const VecX q0 = rig::rest_pose(f.skeleton);
  std::vector<VecX> poses;
  for (int i = 0; i < rest; ++i) poses.push_back(q0);
  for (int i = 1; i <= ramp; ++i) poses.push_back(q0 + (through - q0) * (double(i) / ramp));
  for (int i = 0; i < hold; ++i) poses.push_back(through * (1.0 + 0.02 * std::sin(0.5 * i)));
  for (int i = ramp - 1; i >= 0; --i) poses.push_back(q0 + (through - q0) * (double(i) / ramp));
  for (int i = 0; i < rest; ++i) poses.push_back(q0);
  rig::Motion motion;
  motion.fps = kFps;
  motion.frames = poses;
  return rig::keyed_from_motion(f.skeleton, motion);
}

VecX hand_in_chest(const Fixture& f) {
  const std::vector<Vec3> at = rig::joint_positions(f.skeleton, rig::rest_pose(f.skeleton));
  return pushed(f, "LeftHand", 0.5 * (at[f.skeleton.find("Chest")] + at[f.skeleton.find("Neck")]));
}

// The left knee lifted across the right leg (the left foot off the ground, the right one planted).
VecX legs_crossed(const Fixture& f, const Vec3& beyond_right_foot = Vec3(-0.05, 0.3, 0.05)) {
  const std::vector<Vec3> at = rig::joint_positions(f.skeleton, rig::rest_pose(f.skeleton));
  return pushed(f, "LeftFoot", at[f.skeleton.find("RightFoot")] + beyond_right_foot);
}

// The key of `motion` at time t (repair keeps every key time of the clip; it may add others).
size_t key_at(const rig::KeyedMotion& motion, double t) {
  const auto found = std::find(motion.times.begin(), motion.times.end(), t);
  EXPECT_NE(found, motion.times.end()) << "no key at t = " << t;
  return found == motion.times.end() ? 0 : static_cast<size_t>(found - motion.times.begin());
}

TEST(RepairClip, AHandThroughTheChestComesBackClearAndOnlyAroundTheSpan) {
  const Fixture f;
  const rig::KeyedMotion clip = through_clip(f, hand_in_chest(f));
  ASSERT_FALSE(check_keyed_motion(f.skeleton, f.body, clip).intersection_free) << "the fixture must penetrate";
  RepairOptions options;
  const RepairResult r = repair_clip(f.skeleton, f.body, clip, options);
  EXPECT_TRUE(r.clean);
  const MotionCheck after = check_keyed_motion(f.skeleton, f.body, r.motion, options.margin);
  EXPECT_TRUE(after.intersection_free) << "contact at t = " << after.first_contact_time;
  EXPECT_EQ(r.motion.times.front(), clip.times.front());
  EXPECT_EQ(r.motion.times.back(), clip.times.back());
  ASSERT_FALSE(r.spans.empty());
  for (const RepairSpan& span : r.spans) {
    EXPECT_TRUE(span.fixed);
    EXPECT_FALSE(span.pairs.empty());
    EXPECT_GT(span.keys_changed, 0);
    EXPECT_GT(span.max_joint_change, 0.0);
  }
  // Keys further than the blend window from every span keep their exact values.
  int kept = 0;
  for (size_t k = 0; k < clip.times.size(); ++k) {
    bool near = false;
    for (const RepairSpan& span : r.spans)
      near = near || (clip.times[k] >= span.begin - options.blend && clip.times[k] <= span.end + options.blend);
    if (near) continue;
    ++kept;
    const size_t out = key_at(r.motion, clip.times[k]);
    for (int j = 0; j < f.skeleton.joint_count(); ++j)
      EXPECT_EQ(r.motion.rotation[out][j].coeffs(), clip.rotation[k][j].coeffs()) << "key " << k;
  }
  EXPECT_GT(kept, 0) << "the fixture's rest keys lie outside the windows";
}

// The route around moves every joint; those the contact does not involve go back to the clip: for
// a hand through the chest the legs play exactly as the clip has them (the smallest change, and no
// wobble added where the clip is still).
TEST(RepairClip, JointsTheContactDoesNotInvolveKeepTheClipsMotion) {
  const Fixture f;
  const rig::KeyedMotion clip = through_clip(f, hand_in_chest(f));
  const RepairResult r = repair_clip(f.skeleton, f.body, clip);
  ASSERT_TRUE(r.clean);
  ASSERT_FALSE(r.spans.empty());
  ASSERT_TRUE(r.spans.front().rerouted) << "the hand goes through to the other side: only a route around clears it";
  for (const char* name : {"LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg", "RightFoot"}) {
    const int j = f.skeleton.find(name);
    double furthest = 0.0;
    for (size_t k = 0; k < r.motion.times.size(); ++k)
      furthest = std::max(furthest, rig::rotation_angle_between(sample_clip(clip, r.motion.times[k])[j], r.motion.rotation[k][j]));
    EXPECT_LT(furthest, 1e-6) << name;
  }
}

TEST(RepairClip, IsDeterministic) {
  const Fixture f;
  const rig::KeyedMotion clip = through_clip(f, hand_in_chest(f));
  const RepairResult a = repair_clip(f.skeleton, f.body, clip);
  const RepairResult b = repair_clip(f.skeleton, f.body, clip);
  for (size_t k = 0; k < clip.times.size(); ++k)
    for (int j = 0; j < f.skeleton.joint_count(); ++j)
      EXPECT_EQ(a.motion.rotation[k][j].coeffs(), b.motion.rotation[k][j].coeffs());
}

TEST(RepairClip, ReportsProgressPerRoundAndStopsWhenTheCallbackSaysSo) {
  const Fixture f;
  const rig::KeyedMotion clip = through_clip(f, hand_in_chest(f));
  RepairOptions options;
  std::vector<double> fractions;
  options.progress = [&](double fraction) {
    fractions.push_back(fraction);
    return true;
  };
  const RepairResult full = repair_clip(f.skeleton, f.body, clip, options);
  ASSERT_FALSE(fractions.empty());
  EXPECT_EQ(fractions.front(), 0.0);
  for (size_t i = 1; i < fractions.size(); ++i) EXPECT_GT(fractions[i], fractions[i - 1]);
  EXPECT_LT(fractions.back(), 1.0);
  EXPECT_TRUE(full.clean);

  // Stopped before the first round: asked once, and no key was inserted by a round.
  int asked = 0;
  options.progress = [&](double) {
    ++asked;
    return false;
  };
  const RepairResult stopped = repair_clip(f.skeleton, f.body, clip, options);
  EXPECT_EQ(asked, 1);
  EXPECT_LE(stopped.motion.times.size(), full.motion.times.size());
}

TEST(RepairClip, LeavesAClearClipAsItIs) {
  const Fixture f;
  VecX wave = rig::rest_pose(f.skeleton);
  wave[3 * f.skeleton.find("LeftArm") + 2] = 0.6;
  const rig::KeyedMotion clip = through_clip(f, wave);
  ASSERT_TRUE(check_keyed_motion(f.skeleton, f.body, clip, 0.002).intersection_free);
  const RepairResult r = repair_clip(f.skeleton, f.body, clip);
  EXPECT_TRUE(r.clean);
  EXPECT_TRUE(r.spans.empty());
  for (size_t k = 0; k < clip.times.size(); ++k)
    for (int j = 0; j < f.skeleton.joint_count(); ++j)
      EXPECT_EQ(r.motion.rotation[k][j].coeffs(), clip.rotation[k][j].coeffs());
}

TEST(RepairClip, CrossedLegsSeparateWithThePlantedFootHeld) {
  const Fixture f;
  const rig::KeyedMotion clip = through_clip(f, legs_crossed(f));
  ASSERT_FALSE(check_keyed_motion(f.skeleton, f.body, clip).intersection_free) << "the fixture must penetrate";
  const int toe = f.skeleton.find("RightToeEnd");
  const std::vector<std::vector<int>> planted = planted_joints(f.skeleton, clip);
  for (size_t k = 0; k < clip.times.size(); ++k)
    EXPECT_NE(std::find(planted[k].begin(), planted[k].end(), toe), planted[k].end()) << "key " << k;
  const RepairResult r = repair_clip(f.skeleton, f.body, clip);
  EXPECT_TRUE(r.clean);
  rig::Motion before, after;
  for (size_t k = 0; k < clip.times.size(); ++k) {
    auto at = [&](const std::vector<Quat>& local) {
      VecX q(f.skeleton.coordinate_count());
      for (int j = 0; j < f.skeleton.joint_count(); ++j)
        q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(f.skeleton.joint(j), local[j]);
      return rig::joint_positions(f.skeleton, q)[toe];
    };
    EXPECT_LT((at(r.motion.rotation[key_at(r.motion, clip.times[k])]) - at(clip.rotation[k])).norm(), 1e-3)
        << "key " << k;
  }
}

TEST(RepairClip, ReportsASpanItCannotFixWithoutMovingAPlantedFoot) {
  const Fixture f;
  // Both feet on the ground with the legs through each other: no change that holds both feet clears them.
  const rig::KeyedMotion clip = through_clip(f, legs_crossed(f, Vec3(-0.05, 0.1, 0.0)));
  const std::vector<std::vector<int>> planted = planted_joints(f.skeleton, clip);
  ASSERT_EQ(planted[clip.times.size() / 2].size(), 2u) << "both toes rest on the ground mid-clip";
  const RepairResult r = repair_clip(f.skeleton, f.body, clip);
  EXPECT_FALSE(r.clean);
  bool unfixed = false;
  for (const RepairSpan& span : r.spans) unfixed = unfixed || !span.fixed;
  EXPECT_TRUE(unfixed);
  EXPECT_LT(r.min_clearance, RepairOptions{}.margin);
  // Without holding planted feet it can be done.
  RepairOptions free_feet;
  free_feet.hold_planted_feet = false;
  EXPECT_TRUE(repair_clip(f.skeleton, f.body, clip, free_feet).clean);
}

// As smooth as the original (clip_smoothness.h): the repaired hand turns no harder than the clip
// already does around the span, and wobbles no more.
TEST(RepairClip, AddsNoCornerAndNoJitterToAHandThroughTheChest) {
  const Fixture f;
  const RepairResult r = repair_clip(f.skeleton, f.body, through_clip(f, hand_in_chest(f)));
  ASSERT_FALSE(r.spans.empty());
  for (const RepairSpan& span : r.spans) {
    EXPECT_GT(span.smoothness_before.sharpest_corner, 0.0) << "the clip's ramps turn";
    EXPECT_LE(span.smoothness_after.sharpest_corner, span.smoothness_before.sharpest_corner * (1.0 + kCornerSlack));
    EXPECT_LE(span.smoothness_after.jitter, span.smoothness_before.jitter);
    EXPECT_LE(span.smoothness_after.back_and_forth, span.smoothness_before.back_and_forth * (1.0 + kCornerSlack));
    RecordProperty("corner_rad_s", std::to_string(span.smoothness_before.sharpest_corner) + " -> " +
                                       std::to_string(span.smoothness_after.sharpest_corner));
    RecordProperty("jitter", std::to_string(span.smoothness_before.jitter) + " -> " + std::to_string(span.smoothness_after.jitter));
    RecordProperty("back_and_forth_rad_s", std::to_string(span.smoothness_before.back_and_forth) + " -> " +
                                               std::to_string(span.smoothness_after.back_and_forth));
  }
}

// Pushing out key by key (each key's separation on its own, the planted foot held) leaves a change
// that turns hard and hitches; smoothing it where it stays clear takes the corners back near the
// clip's own and the hitches out, and keeps the result clear.
TEST(RepairClip, SmoothingTakesOutTheCornersOfPushingOutKeyByKey) {
  const Fixture f;
  const rig::KeyedMotion clip = through_clip(f, legs_crossed(f));
  RepairOptions raw;
  raw.smooth = false;
  const RepairResult rough = repair_clip(f.skeleton, f.body, clip, raw);
  const RepairResult smooth = repair_clip(f.skeleton, f.body, clip);
  ASSERT_TRUE(rough.clean);
  EXPECT_TRUE(smooth.clean);
  ASSERT_EQ(smooth.spans.size(), rough.spans.size());
  for (size_t i = 0; i < smooth.spans.size(); ++i) {
    const RepairSpan& s = smooth.spans[i];
    const RepairSpan& r = rough.spans[i];
    EXPECT_LT(s.smoothness_after.sharpest_corner, 0.25 * r.smoothness_after.sharpest_corner);
    // With a planted foot held: no sharper than the clip (key by key alone, 2.02 against its 1.63
    // rad/s, where keys inserted milliseconds apart share a kink), and no jitter beyond the clip's:
    // the reversals that pushing out key by key adds taken out again (59 unsmoothed; 25 key by key
    // alone; 11 with blocks at most 8 keys wide).
    EXPECT_LE(s.smoothness_after.sharpest_corner, s.smoothness_before.sharpest_corner * (1.0 + kCornerSlack));
    EXPECT_LE(s.smoothness_after.jitter, s.smoothness_before.jitter);
    // No hitch: the change eases into the motion either side. (Moved straight toward the keys
    // either side, the blocks left a foot stopping from 1.3 rad/s within a key: 0.55 against the
    // clip's 0.13 rad/s.)
    EXPECT_LE(s.smoothness_after.back_and_forth, kHitchSlack * s.smoothness_before.back_and_forth);
    RecordProperty("corner_rad_s", std::to_string(s.smoothness_before.sharpest_corner) + " -> " +
                                       std::to_string(s.smoothness_after.sharpest_corner) + " (unsmoothed " +
                                       std::to_string(r.smoothness_after.sharpest_corner) + ")");
    RecordProperty("jitter", std::to_string(s.smoothness_before.jitter) + " -> " + std::to_string(s.smoothness_after.jitter) +
                                 " (unsmoothed " + std::to_string(r.smoothness_after.jitter) + ")");
    RecordProperty("back_and_forth_rad_s", std::to_string(s.smoothness_before.back_and_forth) + " -> " +
                                               std::to_string(s.smoothness_after.back_and_forth) + " (unsmoothed " +
                                               std::to_string(r.smoothness_after.back_and_forth) + ")");
  }
}

// The report describes the clip as written, smoothing included: over each span's window its keys
// that differ from the clip, the largest turn of a joint away from the clip there and the largest
// move of a joint. (Read before the smoothing, the crossed legs' report described keys that were
// never written.)
TEST(RepairClip, ReportsTheChangeOfTheClipItWrites) {
  const Fixture f;
  const rig::KeyedMotion clip = through_clip(f, legs_crossed(f));
  RepairOptions options;
  const RepairResult r = repair_clip(f.skeleton, f.body, clip, options);
  ASSERT_TRUE(r.clean);
  ASSERT_FALSE(r.spans.empty());
  for (const RepairSpan& span : r.spans) {
    ASSERT_FALSE(span.rerouted) << "the fixture is pushed out, not routed round";
    int changed = 0;
    double turn = 0.0, move = 0.0;
    for (size_t k = 0; k < r.motion.times.size(); ++k) {
      const double t = r.motion.times[k];
      if (t < span.begin - options.blend || t > span.end + options.blend) continue;
      const auto own = std::find(clip.times.begin(), clip.times.end(), t);
      const std::vector<Quat> was = own != clip.times.end() ? clip.rotation[own - clip.times.begin()] : sample_clip(clip, t);
      double most = 0.0;
      for (int j = 0; j < f.skeleton.joint_count(); ++j) most = std::max(most, rig::rotation_angle_between(was[j], r.motion.rotation[k][j]));
      if (most == 0.0) continue;
      ++changed;
      turn = std::max(turn, most);
      rig::JointFrames before, after;
      rig::frames_from_rotations(f.skeleton, was, nullptr, before);
      rig::frames_from_rotations(f.skeleton, r.motion.rotation[k], nullptr, after);
      for (int j = 0; j < f.skeleton.joint_count(); ++j) move = std::max(move, (after.position[j] - before.position[j]).norm());
    }
    EXPECT_EQ(span.keys_changed, changed);
    EXPECT_NEAR(span.max_joint_change, turn, 1e-9);
    EXPECT_NEAR(span.max_displacement, move, 1e-9);
  }
}

// A key read from a file is rounded to floats: a locked axis can read 2e-8 rad outside its limit.
// Its coordinates are still the ones within the limits, not the Euler twin half a turn out that a
// reference near the twin would pick (from which no route can be walked: the twin is outside).
TEST(RepairKeys, AFloatRoundedKeyReadsWithinItsLimitsNotAsItsTwin) {
  const Fixture f;
  const int j = f.skeleton.find("LeftForeArm");  // z locked at 0
  const rig::Joint& joint = f.skeleton.joint(j);
  const Vec3 e(0.5, -1.0, 2e-8);
  std::vector<Quat> local(f.skeleton.joint_count());
  for (int i = 0; i < f.skeleton.joint_count(); ++i) local[i] = rig::local_rotation(f.skeleton.joint(i), Vec3::Zero());
  local[j] = rig::local_rotation(joint, e);
  VecX reference = VecX::Zero(f.skeleton.coordinate_count());
  reference.segment<3>(3 * j) = Vec3(rig::wrap_angle(e.x() + kPi), rig::wrap_angle(kPi - e.y()), rig::wrap_angle(e.z() + kPi));
  const VecX q = repair_detail::pose_near(f.skeleton, local, reference);
  for (int c = 0; c < 3; ++c) {
    EXPECT_GE(q[3 * j + c], joint.limits[c].lo - 1e-6) << "axis " << c;
    EXPECT_LE(q[3 * j + c], joint.limits[c].hi + 1e-6) << "axis " << c;
  }
}

// The same key is one pose whoever reads it: a triple within float rounding of a limit (5e-6 rad
// past it) is inside for repair's reading (pose_near) as for the file reader's
// (coordinates_from_local_rotation), and both keep it rather than its twin, which lies inside a
// joint this loose as well. (Repair once read 1e-6 as inside and took the twin.)
TEST(RepairKeys, AKeyAHairPastALimitReadsAsTheFileReaderReadsIt) {
  const Fixture f;
  std::vector<rig::Joint> joints = f.skeleton.joints();
  const int j = f.skeleton.find("LeftArm");
  joints[j].has_limits = true;
  joints[j].limits = {rig::AngleRange{-kPi, kPi}, rig::AngleRange{-2.5, 2.5}, rig::AngleRange{-kPi, 0.0}};
  const rig::Skeleton loose(joints, f.skeleton.root_frame());
  const Vec3 e(0.5, 1.0, 5e-6);
  const Vec3 twin = rig::euler_twin(e);
  ASSERT_GT(rig::limit_violation(loose.joint(j), e), 1e-6);
  ASSERT_EQ(rig::limit_violation(loose.joint(j), twin), 0.0) << "the twin lies inside";
  std::vector<Quat> local(loose.joint_count());
  for (int i = 0; i < loose.joint_count(); ++i) local[i] = rig::local_rotation(loose.joint(i), Vec3::Zero());
  local[j] = rig::local_rotation(loose.joint(j), e);
  const Vec3 read = rig::coordinates_from_local_rotation(loose.joint(j), local[j]);
  EXPECT_LT((read - e).norm(), 1e-9);
  VecX reference = VecX::Zero(loose.coordinate_count());
  reference.segment<3>(3 * j) = e;
  const VecX q = repair_detail::pose_near(loose, local, reference);
  EXPECT_LT((q.segment<3>(3 * j) - read).norm(), 1e-9);
}

}  // namespace
}  // namespace untangle::solver
