#include "analysis/reference_partition.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "base/user_error.h"

namespace modescope {

namespace {

EdgeDescriptor DescriptorOf(ReferenceFrame frame, const FrameModes& f, int agent, int neighbor) {
  return DescribeEdge(frame, f.pos_m[agent], f.offset_m[agent], f.pos_m[neighbor], f.offset_m[neighbor]);
}

}  // namespace

std::vector<EdgeDescriptor> EdgeDescriptors(const std::vector<Scene>& scenes, const Neighborhood& rule,
                                            ReferenceFrame frame) {
  std::vector<EdgeDescriptor> out;
  for (const Scene& scene : scenes) {
    for (int step = 0; step < scene.num_steps; ++step) {
      if (scene.present[step].size() < 2) continue;
      const FrameModes f = PedestriansAtStep(scene, step);
      for (const auto& [i, j] : NeighborPairs(rule, f.pos_m)) out.push_back(DescriptorOf(frame, f, i, j));
    }
  }
  return out;
}

ReferencePartition FitReferencePartition(const std::vector<EdgeDescriptor>& descriptors, int k, uint64_t seed,
                                         ReferenceFrame frame, int attempts) {
  const int n = static_cast<int>(descriptors.size());
  CheckUser(k >= 1 && n >= k, "reference partition: " + std::to_string(n) + " edges, too few for " +
                                  std::to_string(k) + " clusters");
  ReferencePartition r;
  r.frame = frame;
  r.seed = seed;
  r.mean.assign(4, 0.0);
  r.scale.assign(4, 0.0);
  for (const auto& d : descriptors)
    for (int c = 0; c < 4; ++c) r.mean[c] += d[c] / n;
  for (const auto& d : descriptors)
    for (int c = 0; c < 4; ++c) r.scale[c] += (d[c] - r.mean[c]) * (d[c] - r.mean[c]) / n;
  for (double& s : r.scale) s = s > 0 ? std::sqrt(s) : 1.0;
  cv::Mat data(n, 4, CV_32F);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 4; ++c) data.at<float>(i, c) = static_cast<float>((descriptors[i][c] - r.mean[c]) / r.scale[c]);
  cv::Mat labels, centers;
  // OpenCV's k-means++ starts draw from its thread's generator: seeded here, so the same seed
  // gives the same centroids.
  cv::theRNG().state = seed == 0 ? 0x9e3779b97f4a7c15ULL : seed;
  const double compactness = cv::kmeans(data, k, labels, cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 200, 1e-6), attempts,
             cv::KMEANS_PP_CENTERS, centers);
  for (int m = 0; m < k; ++m)
    for (int c = 0; c < 4; ++c) r.centroids.push_back(centers.at<float>(m, c));
  r.compactness = compactness / n;
  if (frame == ReferenceFrame::kAgent) {
    // k-means numbers its clusters by chance: number them by their centroid's relative heading
    // (same direction first), then by distance.
    std::vector<int> order(k);
    for (int m = 0; m < k; ++m) order[m] = m;
    auto at = [&](int m, int c) { return r.centroids[m * 4 + c]; };
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return at(a, 2) != at(b, 2) ? at(a, 2) < at(b, 2) : at(a, 0) < at(b, 0);
    });
    std::vector<double> sorted;
    for (int m : order)
      for (int c = 0; c < 4; ++c) sorted.push_back(at(m, c));
    r.centroids = sorted;
    return r;
  }
  // Every edge (i, j) comes with its reverse (j, i), whose descriptor is the negative: the data are
  // symmetric about 0, so a solution and its mirror image (every centroid negated) fit equally
  // well, and k-means returns one or the other by chance (measured: ARI 0.25 between the two on
  // zara1 val at the same inertia). One of the two is kept by a fixed rule: the centroids' plain
  // sum has a positive first non-zero coordinate.
  std::array<double, 4> sum{};
  for (int m = 0; m < k; ++m)
    for (int c = 0; c < 4; ++c) sum[c] += r.centroids[m * 4 + c];
  for (int c = 0; c < 4; ++c) {
    if (std::abs(sum[c]) < 1e-6) continue;
    if (sum[c] < 0)
      for (double& v : r.centroids) v = -v;
    break;
  }
  return r;
}

int ReferenceLabel(const ReferencePartition& reference, const FrameModes& f, int agent, int neighbor) {
  const EdgeDescriptor d = DescriptorOf(reference.frame, f, agent, neighbor);
  return reference.Label(d.data());
}

FrameModes ReferenceModesAtStep(const ReferencePartition& reference, const Scene& scene, int step,
                                const Neighborhood& rule) {
  FrameModes f = PedestriansAtStep(scene, step);
  if (f.ped_ids.size() < 2) return f;
  for (const auto& [i, j] : NeighborPairs(rule, f.pos_m)) {
    const EdgeDescriptor d = DescriptorOf(reference.frame, f, i, j);
    EdgeMode e;
    e.agent = i;
    e.neighbor = j;
    e.mode = reference.Label(d.data());
    e.probs.assign(reference.Modes(), 0.f);
    e.probs[e.mode] = 1.f;
    f.edges.push_back(std::move(e));
  }
  return f;
}

}  // namespace modescope
