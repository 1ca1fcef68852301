// The reference partition's descriptors (model/edge_descriptor.h) and its fit (analysis/reference_partition.h).
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "analysis/reference_partition.h"
#include "model/edge_descriptor.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("Reference: the agent frame's descriptor by hand, and invariant to rotation and mirroring", "[analysis]") {
  // The agent at the origin heading +x, the neighbour at (3, 4) heading -x: 5 m away, at the
  // bearing atan2(4, 3) from the heading, headings opposite, closing at 0.48 m per step.
  const Eigen::Vector2d pi(0, 0), vi(0.4, 0), pj(3, 4), vj(-0.4, 0);
  const EdgeDescriptor d = DescribeEdge(ReferenceFrame::kAgent, pi, vi, pj, vj);
  CHECK(d[0] == Approx(5.0));
  CHECK(d[1] == Approx(std::atan2(4.0, 3.0)));
  CHECK(d[2] == Approx(M_PI));
  CHECK(d[3] == Approx(0.48));
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(0.65).toRotationMatrix();
  const Eigen::Vector2d shift(7, -2);
  const EdgeDescriptor r = DescribeEdge(ReferenceFrame::kAgent, turn * pi + shift, turn * vi, turn * pj + shift, turn * vj);
  auto mirror = [](const Eigen::Vector2d& v) { return Eigen::Vector2d(v.x(), -v.y()); };
  const EdgeDescriptor m = DescribeEdge(ReferenceFrame::kAgent, mirror(pi), mirror(vi), mirror(pj), mirror(vj));
  for (int c = 0; c < 4; ++c) {
    CHECK(r[c] == Approx(d[c]).margin(1e-12));
    CHECK(m[c] == Approx(d[c]).margin(1e-12));
  }
  // The world frame is the network's features, agent minus neighbour.
  const EdgeDescriptor w = DescribeEdge(ReferenceFrame::kWorld, pi, vi, pj, vj);
  CHECK(w == EdgeDescriptor{-3, -4, 0.8, 0});
  // A standing agent has no heading: its angles are pi / 2.
  const EdgeDescriptor s = DescribeEdge(ReferenceFrame::kAgent, pi, {0.01, 0}, pj, vj);
  CHECK(s[1] == Approx(M_PI / 2));
  CHECK(s[2] == Approx(M_PI / 2));
}

TEST_CASE("Reference: the agent frame's k-means on zara1 finds same heading, opposite closing, opposite opening",
          "[analysis]") {
  const auto scenes = LoadScenes(test::EthUcyDir() + "/zara1/train");
  const Neighborhood rule = Neighborhood::ParseModelRule("radius:4");
  const auto descriptors = EdgeDescriptors(scenes, rule, ReferenceFrame::kAgent);
  const ReferencePartition a = FitReferencePartition(descriptors, 3, 1, ReferenceFrame::kAgent);
  const ReferencePartition b = FitReferencePartition(descriptors, 3, 2, ReferenceFrame::kAgent);
  CHECK(a.frame == ReferenceFrame::kAgent);
  // Numbered by relative heading: cluster 1 walks the same way (small angle), 2 and 3 the opposite
  // way (centroids are means, pulled towards pi / 2 by the standing agents they hold).
  auto centroid = [](const ReferencePartition& r, int m, int c) { return r.centroids[m * 4 + c] * r.scale[c] + r.mean[c]; };
  CHECK(centroid(a, 0, 2) < M_PI / 3);
  CHECK(centroid(a, 1, 2) > M_PI / 2);
  CHECK(centroid(a, 2, 2) > M_PI / 2);
  // Of the two opposite ones, one closes (approaching) and one opens.
  CHECK(centroid(a, 1, 3) * centroid(a, 2, 3) < 0);
  // Another seed finds the same clusters under the same numbers.
  long same = 0;
  for (const EdgeDescriptor& d : descriptors) same += a.Label(d.data()) == b.Label(d.data());
  CHECK(same > 0.99 * descriptors.size());
  // The frame round-trips through a checkpoint's options.
  ModelOptions o;
  o.reference = a;
  o.anchor = 1;
  o.social_feature = SocialFeature::kShared;
  CHECK(ModelOptions::FromJson(o.ToJson(), "test").reference.frame == ReferenceFrame::kAgent);
  o.reference.frame = ReferenceFrame::kWorld;
  CHECK(o.ToJson().find("\"frame\"") == std::string::npos);
}
