#include "solver/pair_lanes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/types.h"
#include "rig/segment_distance.h"

namespace untangle::solver {
namespace {

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

// Segments of every kind the lanes must get right: crossing, parallel, collinear, touching, one or
// both points, clamps at either end, signed zeros.
struct Segments {
  std::vector<double> x, y, z, ax, ay, az, length2;
  void add(const Vec3& start, const Vec3& axis) {
    x.push_back(start.x()), y.push_back(start.y()), z.push_back(start.z());
    ax.push_back(axis.x()), ay.push_back(axis.y()), az.push_back(axis.z());
    length2.push_back(axis.squaredNorm());
  }
  Vec3 start(int i) const { return {x[i], y[i], z[i]}; }
  Vec3 axis(int i) const { return {ax[i], ay[i], az[i]}; }
};

Segments awkward_segments() {
  Segments s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  auto random = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 40; ++i) s.add(random(), random());
  s.add({0, 0, 0}, {0.2, 0, 0});
  s.add({0, 0.05, 0}, {0.2, 0, 0});      // parallel to the last
  s.add({0.3, 0, 0}, {0.1, 0, 0});       // collinear, apart
  s.add({0.1, 0, 0}, {0, 0.1, 0});       // touching the axis of the first
  s.add({0.05, 0.02, 0.01}, {0, 0, 0});  // a point
  s.add({-0.1, 0.1, 0}, {0, 0, 0});      // another
  s.add({0, 0, 0}, {-0.2, 0, 0});        // the first reversed
  s.add({0.2, 0, 0}, {0, 0, 1e-8});      // shorter than closest_parameters' point length
  // A pair whose s comes out -0 (a product of -0 axes): std::clamp keeps the sign, a max with its
  // operands the other way round would not, and the closest point shows it, its start being -0
  // (-0 + s 0.2 is -0 for s = -0 and 0 for s = 0). Both starts -0, so that r = p1 - p2 is 0.
  s.add({-0.0, 0.05, 0.05}, {0.2, -0.0, -0.0});
  s.add({-0.0, 0, 0}, {-0.0, 0.1, 0.1});
  return s;
}

// Every pair of the awkward segments, by the lanes (when this processor has them) and by
// rig::closest_parameters, the energy's scalar kernel: the same bits, or paths would depend on the
// machine they are solved on.
TEST(PairLanes, GiveTheScalarKernelsBitsForEveryKindOfPair) {
  const Segments s = awkward_segments();
  const int n = static_cast<int>(s.x.size());
  std::vector<int> a, b;
  std::vector<double> ra, rb;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      a.push_back(i), b.push_back(j);
      ra.push_back(0.01 * (i % 5)), rb.push_back(0.013 * (j % 3));
    }
  const int pairs = static_cast<int>(a.size());
  std::vector<int> listed;  // every third pair, backwards: the lanes read through a list too
  for (int k = pairs - 1; k >= 0; k -= 3) listed.push_back(k);
  const std::vector<int>* const lists[] = {nullptr, &listed};
  for (const std::vector<int>* list : lists) {
    const int count = list ? static_cast<int>(list->size()) : pairs;
    std::vector<double> clearance(count), ox(count), oy(count), oz(count), sx(count), sy(count), sz(count),
        distance(count);
    lanes::pair_geometry({s.x.data(), s.y.data(), s.z.data(), s.ax.data(), s.ay.data(), s.az.data(), s.length2.data()},
                         {a.data(), b.data(), ra.data(), rb.data()}, list ? list->data() : nullptr, count,
                         {clearance.data(), ox.data(), oy.data(), oz.data(), sx.data(), sy.data(), sz.data(),
                          distance.data()});
    for (int k = 0; k < count; ++k) {
      const int p = list ? (*list)[k] : k;
      double s_expected, t;
      Vec3 separation;
      rig::closest_parameters(s.start(a[p]), s.axis(a[p]), s.length2[a[p]], s.start(b[p]), s.axis(b[p]),
                              s.length2[b[p]], s_expected, t, separation);
      const double d = separation.norm();
      const Vec3 on1 = s.start(a[p]) + s_expected * s.axis(a[p]);
      SCOPED_TRACE(testing::Message() << "pair " << p << " (segments " << a[p] << ", " << b[p] << ")");
      EXPECT_TRUE(same_bits(ox[k], on1.x()) && same_bits(oy[k], on1.y()) && same_bits(oz[k], on1.z()))
          << Vec3(ox[k], oy[k], oz[k]).transpose() << " against " << on1.transpose();
      EXPECT_TRUE(same_bits(sx[k], separation.x()) && same_bits(sy[k], separation.y()) && same_bits(sz[k], separation.z()));
      EXPECT_TRUE(same_bits(distance[k], d)) << distance[k] << " against " << d;
      EXPECT_TRUE(same_bits(clearance[k], d - ra[p] - rb[p]));
    }
  }
  if (!lanes::available()) GTEST_SKIP() << "no AVX2 here: only the scalar kernel was compared with itself";
}

}  // namespace
}  // namespace untangle::solver
