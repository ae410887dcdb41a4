// Four pairs' closest axis points at once (pair_lanes.h). Each step below is the scalar kernel's
// (rig::closest_parameters, then scalar_pair's distance and closest point) in the same order:
// Eigen's 3-vector dot is (x0 y0 + x1 y1) + x2 y2, std::clamp(v, 0, 1) is max(0, v) then min(1, ·)
// with the bound as the first operand (so that -0 and NaN come through as std::clamp's do).
#include "solver/pair_lanes.h"

#include "rig/segment_distance.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define UNTANGLE_PAIR_LANES 1
#endif

namespace untangle::solver::lanes {

namespace {

// closest_parameters' own: an axis with a squared length this small is a point.
constexpr double kTiny = rig::kTinyLength2;

// One pair, by the scalar kernel itself.
void scalar_pair(const SegmentArrays& g, const PairArrays& p, int pair, int k, const GeometryOut& out) {
  const int a = p.a[pair], b = p.b[pair];
  double s, t;
  Vec3 separation;
  const Vec3 start(g.x[a], g.y[a], g.z[a]), axis(g.ax[a], g.ay[a], g.az[a]);
  rig::closest_parameters(start, axis, g.length2[a], Vec3(g.x[b], g.y[b], g.z[b]), Vec3(g.ax[b], g.ay[b], g.az[b]),
                          g.length2[b], s, t, separation);
  const Vec3 on1 = start + s * axis;
  out.ox[k] = on1.x();
  out.oy[k] = on1.y();
  out.oz[k] = on1.z();
  out.distance[k] = separation.norm();
  out.clearance[k] = out.distance[k] - p.radius_a[pair] - p.radius_b[pair];
  out.sx[k] = separation.x();
  out.sy[k] = separation.y();
  out.sz[k] = separation.z();
}

#if defined(UNTANGLE_PAIR_LANES)
__attribute__((target("avx2"))) inline __m256d dot4(__m256d x0, __m256d x1, __m256d x2, __m256d y0, __m256d y1,
                                                    __m256d y2) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(x0, y0), _mm256_mul_pd(x1, y1)), _mm256_mul_pd(x2, y2));
}

// Four segments' values: scalar loads, faster than AVX2's gather on the project's EPYC.
__attribute__((target("avx2"))) inline __m256d load4(const double* v, const int* i) {
  return _mm256_setr_pd(v[i[0]], v[i[1]], v[i[2]], v[i[3]]);
}

__attribute__((target("avx2"))) inline __m256d clamp01(__m256d v) {
  return _mm256_min_pd(_mm256_set1_pd(1.0), _mm256_max_pd(_mm256_setzero_pd(), v));
}

// Every whole batch of four of the count pairs (a batch with a point-like axis by the scalar
// kernel); returns how many pairs that was, leaving the count % 4 after them to the caller.
__attribute__((target("avx2"))) int four_at_once(const SegmentArrays& g, const PairArrays& p, const int* list,
                                                 int count, const GeometryOut& out) {
  const __m256d tiny = _mm256_set1_pd(kTiny);
  int k = 0;
  for (; k + 4 <= count; k += 4) {
    int ia[4], ib[4], pair[4];
    for (int l = 0; l < 4; ++l) {
      pair[l] = list ? list[k + l] : k + l;
      ia[l] = p.a[pair[l]];
      ib[l] = p.b[pair[l]];
    }
    const __m256d A = load4(g.length2, ia), E = load4(g.length2, ib);
    const __m256d point = _mm256_or_pd(_mm256_cmp_pd(A, tiny, _CMP_LE_OQ), _mm256_cmp_pd(E, tiny, _CMP_LE_OQ));
    if (_mm256_movemask_pd(point) != 0) {
      for (int l = 0; l < 4; ++l) scalar_pair(g, p, pair[l], k + l, out);
      continue;
    }
    const __m256d ax = load4(g.ax, ia), ay = load4(g.ay, ia), az = load4(g.az, ia);
    const __m256d bx = load4(g.ax, ib), by = load4(g.ay, ib), bz = load4(g.az, ib);
    const __m256d px = load4(g.x, ia), py = load4(g.y, ia), pz = load4(g.z, ia);
    const __m256d rx = _mm256_sub_pd(px, load4(g.x, ib));
    const __m256d ry = _mm256_sub_pd(py, load4(g.y, ib));
    const __m256d rz = _mm256_sub_pd(pz, load4(g.z, ib));
    const __m256d f = dot4(bx, by, bz, rx, ry, rz);
    const __m256d c = dot4(ax, ay, az, rx, ry, rz);
    const __m256d bb = dot4(ax, ay, az, bx, by, bz);
    const __m256d denom = _mm256_sub_pd(_mm256_mul_pd(A, E), _mm256_mul_pd(bb, bb));
    const __m256d s_free = clamp01(_mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(bb, f), _mm256_mul_pd(c, E)), denom));
    const __m256d skew = _mm256_cmp_pd(denom, _mm256_mul_pd(_mm256_mul_pd(tiny, A), E), _CMP_GT_OQ);
    const __m256d s0 = _mm256_and_pd(skew, s_free);  // 0 where the axes are parallel
    const __m256d t_free = _mm256_div_pd(_mm256_add_pd(_mm256_mul_pd(bb, s0), f), E);
    const __m256d t = clamp01(t_free);
    const __m256d s_clamped = clamp01(_mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(bb, t), c), A));
    const __m256d s = _mm256_blendv_pd(s_clamped, s0, _mm256_cmp_pd(t, t_free, _CMP_EQ_OQ));
    const __m256d sx = _mm256_sub_pd(_mm256_add_pd(rx, _mm256_mul_pd(s, ax)), _mm256_mul_pd(t, bx));
    const __m256d sy = _mm256_sub_pd(_mm256_add_pd(ry, _mm256_mul_pd(s, ay)), _mm256_mul_pd(t, by));
    const __m256d sz = _mm256_sub_pd(_mm256_add_pd(rz, _mm256_mul_pd(s, az)), _mm256_mul_pd(t, bz));
    const __m256d distance = _mm256_sqrt_pd(dot4(sx, sy, sz, sx, sy, sz));
    const __m256d ra = load4(p.radius_a, pair), rb = load4(p.radius_b, pair);
    _mm256_storeu_pd(out.clearance + k, _mm256_sub_pd(_mm256_sub_pd(distance, ra), rb));
    _mm256_storeu_pd(out.ox + k, _mm256_add_pd(px, _mm256_mul_pd(s, ax)));
    _mm256_storeu_pd(out.oy + k, _mm256_add_pd(py, _mm256_mul_pd(s, ay)));
    _mm256_storeu_pd(out.oz + k, _mm256_add_pd(pz, _mm256_mul_pd(s, az)));
    _mm256_storeu_pd(out.sx + k, sx);
    _mm256_storeu_pd(out.sy + k, sy);
    _mm256_storeu_pd(out.sz + k, sz);
    _mm256_storeu_pd(out.distance + k, distance);
  }
  return k;
}
#endif

}  // namespace

bool available() {
#if defined(UNTANGLE_PAIR_LANES)
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  return has_avx2;
#else
  return false;
#endif
}

void pair_geometry(const SegmentArrays& segments, const PairArrays& pairs, const int* list, int count,
                   const GeometryOut& out) {
  int k = 0;
#if defined(UNTANGLE_PAIR_LANES)
  if (available()) k = four_at_once(segments, pairs, list, count, out);
#endif
  for (; k < count; ++k) scalar_pair(segments, pairs, list ? list[k] : k, k, out);
}

}  // namespace untangle::solver::lanes
