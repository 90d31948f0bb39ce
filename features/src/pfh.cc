#include "agpush/features/pfh.h"

#include "agpush/features/octree_cells.h"

#include <pcl/features/pfh_tools.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

namespace agpush::features {

void PfhOptions::Validate() const {
  if (max_pair_points < 2)
    throw std::invalid_argument("pfh options: max_pair_points must be >= 2, got " + std::to_string(max_pair_points));
}

std::vector<int> PfhSubsample(const DescriptorInput& input, int max_pair_points) {
  const auto& cloud = *input.cloud.points;
  std::vector<int> all(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) all[i] = static_cast<int>(i);
  if (cloud.size() <= static_cast<std::size_t>(max_pair_points)) return all;

  Eigen::Matrix3Xf p(3, static_cast<Eigen::Index>(cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = cloud[i].getVector3fMap();
  const CellBox box = TightBox(p);
  double leaf = std::max(1e-6, static_cast<double>(box.extent.norm()) / std::sqrt(static_cast<double>(max_pair_points)));
  while (true) {
    const Eigen::Vector3d dims = (box.extent.cast<double>() / leaf).array().floor() + 1.0;
    std::unordered_set<std::int64_t> seen;
    std::vector<int> picked;
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      const Eigen::Vector3d c = ((p.col(i) - box.min).cast<double>() / leaf).array().floor();
      const auto key = static_cast<std::int64_t>(c.x() + dims.x() * (c.y() + dims.y() * c.z()));
      if (seen.insert(key).second) picked.push_back(static_cast<int>(i));
      if (picked.size() > static_cast<std::size_t>(max_pair_points)) break;
    }
    if (picked.size() <= static_cast<std::size_t>(max_pair_points)) return picked;
    leaf *= 1.1;
  }
}

namespace {

// The bin of theta = atan2(y, x) without atan2 where the direction (x, y) is
// clearly inside one: the bin edges are at -3π/5, -π/5, π/5, 3π/5, and ±π
// (where atan2 jumps). "Clearly" is an angle of 1e-5 rad, forty times the
// error of glibc's atan2f there (≤ 2 ulp of π); closer ones (and NaN) give
// -1. Within a half plane, theta ≥ t ⇔ cos t·y − sin t·x ≥ 0. Scaling x and
// y by one positive factor changes nothing.
int ThetaBin(double x, double y) {
  static const double kCos = std::cos(M_PI / 5), kSin = std::sin(M_PI / 5);
  static const double kCos3 = std::cos(3 * M_PI / 5), kSin3 = std::sin(3 * M_PI / 5);
  const double margin2 = 1e-10 * (x * x + y * y);
  if (!(y * y > margin2) && !(x > 0)) return -1;  // at ±π, where the sign of a zero y decides
  // Lower half plane: t = −π/5 and −3π/5 are (kCos, −kSin) and (kCos3, −kSin3).
  const bool upper = y > 0;
  const double c1 = upper ? kCos * y - kSin * x : kCos * y + kSin * x;
  const double c3 = upper ? kCos3 * y - kSin3 * x : kCos3 * y + kSin3 * x;
  if (!(c1 * c1 > margin2) || !(c3 * c3 > margin2)) return -1;
  if (upper) return 2 + (c1 >= 0) + (c3 >= 0);
  return (c3 >= 0) + (c1 >= 0);
}

// The bin of a cosine f = num / sqrt(den2) (edges ±0.2, ±0.6), from squares,
// or -1 within 1e-5 of an edge.
int CosineBin(double num, double den2) {
  const double n2 = num * num;
  int k = 0;
  for (const double e : {0.2, 0.6}) {
    const double lo = (e - 1e-5) * (e - 1e-5) * den2, hi = (e + 1e-5) * (e + 1e-5) * den2;
    if (!(n2 < lo || n2 > hi)) return -1;
    k += n2 > hi;
  }
  return num >= 0 ? 2 + k : 2 - k;
}

// The pair's bin from exact arithmetic on its (float) inputs, without a
// division and with one square root, where every feature is at least 1e-5
// from a bin edge, so that PCL's float rounding (about 1e-7 here) cannot
// cross it; else -2. Pairs whose frame is ill-conditioned (the line within
// about 6° of the first normal, or the second normal within 6° of v), where
// PCL's rounding is larger, also give -2.
int DecidedPairBin(const Eigen::Vector4f& p1, const Eigen::Vector4f& n1, const Eigen::Vector4f& p2,
                   const Eigen::Vector4f& n2) {
  constexpr int kUndecided = -2;
  const Eigen::Vector4f dp_f = p2 - p1;  // PCL's float difference
  const Eigen::Vector3d d = dp_f.head<3>().cast<double>();
  const Eigen::Vector3d m1 = n1.head<3>().cast<double>(), m2 = n2.head<3>().cast<double>();
  const double dd = d.squaredNorm();
  if (!(dd > 1e-30)) return kUndecided;
  const double e1 = m1.dot(d), e2 = m2.dot(d);
  // acos|a1| > acos|a2| ⇔ |a1| < |a2|, away from a tie and from |a| = 1.
  const double gap = std::fabs(e1) - std::fabs(e2);
  if (!(gap * gap > 1e-10 * dd) || !(e1 * e1 < 0.9999 * dd) || !(e2 * e2 < 0.9999 * dd)) return kUndecided;
  const bool swap = gap < 0;
  const Eigen::Vector3d& u = swap ? m2 : m1;
  const Eigen::Vector3d& n = swap ? m1 : m2;
  const Eigen::Vector3d dir = swap ? Eigen::Vector3d(-d) : d;
  const int b3 = CosineBin(swap ? -e2 : e1, dd);
  const Eigen::Vector3d c = dir.cross(u);  // v·|c|
  const double cc = c.squaredNorm(), uu = u.squaredNorm(), nn = n.squaredNorm();
  if (!(cc > 0.01 * dd * uu)) return kUndecided;
  const int b2 = CosineBin(c.dot(n), cc);
  const double rc = std::sqrt(cc);
  const double x = u.dot(n), y = u.cross(c).dot(n);  // (w·n)·|c| = y
  if (!(x * x * cc + y * y > 0.01 * cc * uu * nn)) return kUndecided;
  const int b1 = ThetaBin(x * rc, y);
  if (b1 < 0 || b2 < 0 || b3 < 0) return kUndecided;
  return b1 + kPfhSubdivisions * b2 + kPfhSubdivisions * kPfhSubdivisions * b3;
}

// Inlined into the pair loops, so that the out-of-order core overlaps the
// long sqrt/div chains of consecutive pairs.
[[gnu::always_inline]] inline int PairBin(const Eigen::Vector4f& p1, const Eigen::Vector4f& n1,
                                          const Eigen::Vector4f& p2, const Eigen::Vector4f& n2) {
  if (const int decided = DecidedPairBin(p1, n1, p2, n2); decided != -2) return decided;
  // pcl::computePairFeatures' arithmetic, Eigen expression for expression so
  // that every float is PCL's, but the two acos and the atan2 only where the
  // bin needs them: the swap test acos|a1| > acos|a2| is |a1| < |a2| where
  // they differ by more than acosf's error can bridge.
  constexpr int s = kPfhSubdivisions;
  Eigen::Vector4f dp2p1 = p2 - p1;
  dp2p1[3] = 0.0f;
  const float f4 = dp2p1.norm();
  if (f4 == 0.0f) return -1;
  Eigen::Vector4f n1_copy = n1, n2_copy = n2;
  n1_copy[3] = n2_copy[3] = 0.0f;
  const float angle1 = n1_copy.dot(dp2p1) / f4;
  const float angle2 = n2_copy.dot(dp2p1) / f4;
  const float a1 = std::fabs(angle1), a2 = std::fabs(angle2);
  bool swap;
  if (a1 <= 1.0f && a2 <= 1.0f && std::fabs(a1 - a2) > 1e-6f) {
    swap = a1 < a2;  // acos is decreasing; its float errors (< 3e-7) cannot reorder these
  } else {
    swap = std::acos(a1) > std::acos(a2);
  }
  float f3;
  if (swap) {
    n1_copy = n2;
    n2_copy = n1;
    n1_copy[3] = n2_copy[3] = 0.0f;
    dp2p1 *= (-1);
    f3 = -angle2;
  } else {
    f3 = angle1;
  }
  Eigen::Vector4f v = dp2p1.cross3(n1_copy);
  v[3] = 0.0f;
  const float v_norm = v.norm();
  if (v_norm == 0.0f) return -1;
  v /= v_norm;
  Eigen::Vector4f w = n1_copy.cross3(v);
  v[3] = 0.0f;
  const float f2 = v.dot(n2_copy);
  w[3] = 0.0f;
  const float y = w.dot(n2_copy), x = n1_copy.dot(n2_copy);
  int b1 = ThetaBin(x, y);
  if (b1 < 0) {
    const float d_pi = 1.0f / (2.0f * static_cast<float>(M_PI));
    b1 = std::clamp(static_cast<int>(std::floor(s * ((std::atan2(y, x) + M_PI) * d_pi))), 0, s - 1);
  }
  const int b2 = std::clamp(static_cast<int>(std::floor(s * ((f2 + 1.0) * 0.5))), 0, s - 1);
  const int b3 = std::clamp(static_cast<int>(std::floor(s * ((f3 + 1.0) * 0.5))), 0, s - 1);
  return b1 + s * b2 + s * s * b3;
}

}  // namespace

int PfhPairBin(const Eigen::Vector4f& p1, const Eigen::Vector4f& n1, const Eigen::Vector4f& p2,
               const Eigen::Vector4f& n2) {
  return PairBin(p1, n1, p2, n2);
}

namespace {

Eigen::VectorXf FromCounts(const std::array<int, kPfhDims>& counts, std::size_t n) {
  Eigen::VectorXf hist = Eigen::VectorXf::Zero(kPfhDims);
  if (n < 2) return hist;
  const float hist_incr = 100.0f / static_cast<float>(n * (n - 1) / 2);
  for (int b = 0; b < kPfhDims; ++b)
    for (int c = 0; c < counts[static_cast<std::size_t>(b)]; ++c) hist[b] += hist_incr;
  return hist;
}

}  // namespace

Eigen::VectorXf PfhOverAllPairs(const std::vector<Eigen::Vector4f>& points, const std::vector<Eigen::Vector4f>& normals) {
  std::array<int, kPfhDims> counts{};
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const int b = PairBin(points[i], normals[i], points[j], normals[j]);
      if (b >= 0) ++counts[static_cast<std::size_t>(b)];
    }
  }
  return FromCounts(counts, points.size());
}

PfhPairSet CountPfhPairs(const DescriptorInput& input, const PfhOptions& options) {
  options.Validate();
  PfhPairSet set;
  for (int i : PfhSubsample(input, options.max_pair_points)) {
    set.points.push_back((*input.cloud.points)[static_cast<std::size_t>(i)].getVector4fMap());
    set.normals.push_back((*input.normals)[static_cast<std::size_t>(i)].getNormalVector4fMap());
  }
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const int b = PairBin(set.points[i], set.normals[i], set.points[j], set.normals[j]);
      if (b >= 0) ++set.counts[static_cast<std::size_t>(b)];
    }
  }
  return set;
}

std::pair<Eigen::Vector4f, Eigen::Vector4f> PfhQueryPoint(const DescriptorInput& input, PfhQuery query) {
  if (query == PfhQuery::kCentroid) {
    Eigen::Vector3f mean_n = Eigen::Vector3f::Zero();
    for (const auto& n : *input.normals) mean_n += n.getNormalVector3fMap();
    mean_n.normalize();
    return {Eigen::Vector4f(input.centroid_W.x(), input.centroid_W.y(), input.centroid_W.z(), 1.f),
            Eigen::Vector4f(mean_n.x(), mean_n.y(), mean_n.z(), 0.f)};
  }
  const Eigen::Vector3f c = input.push.p_Wc.cast<float>();
  const Eigen::Vector3f n = input.push.n_W.cast<float>();
  return {Eigen::Vector4f(c.x(), c.y(), c.z(), 1.f), Eigen::Vector4f(n.x(), n.y(), n.z(), 0.f)};
}

Eigen::VectorXf PfhWithQuery(const PfhPairSet& pairs, const Eigen::Vector4f& query_point,
                             const Eigen::Vector4f& query_normal) {
  // The query is point 0 of the pair set: it pairs as (subsample point, query).
  std::array<int, kPfhDims> counts = pairs.counts;
  for (std::size_t i = 0; i < pairs.points.size(); ++i) {
    const int b = PairBin(pairs.points[i], pairs.normals[i], query_point, query_normal);
    if (b >= 0) ++counts[static_cast<std::size_t>(b)];
  }
  return FromCounts(counts, pairs.points.size() + 1);
}

Eigen::VectorXf ComputePfh(const DescriptorInput& input, PfhQuery query, const PfhOptions& options) {
  const auto [point, normal] = PfhQueryPoint(input, query);
  return PfhWithQuery(CountPfhPairs(input, options), point, normal);
}

std::vector<std::string> PfhFeatureNames(const std::string& prefix) {
  std::vector<std::string> names;
  for (int k = 0; k < kPfhSubdivisions; ++k)
    for (int j = 0; j < kPfhSubdivisions; ++j)
      for (int i = 0; i < kPfhSubdivisions; ++i)
        names.push_back(prefix + ".theta" + std::to_string(i) + "_alpha" + std::to_string(j) + "_phi" + std::to_string(k));
  return names;
}

}  // namespace agpush::features
