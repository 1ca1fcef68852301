#pragma once
// How far two labellings of the same edges agree (two models' modes, or a model's
// modes against another labelling): the contingency table, the adjusted Rand
// index, normalised mutual information and the best relabelling of one onto the
// other. Mode numbers are arbitrary per training run, so only these
// permutation-free measures compare runs.
#include <vector>

namespace modescope {

// counts[a][b]: edges labelled a by the first labelling and b by the second.
using Contingency = std::vector<std::vector<long>>;

// Labels are 0-based and below their count; throws UserError when the two differ in length or a label is out of range.
Contingency CrossTabulate(const std::vector<int>& first, int first_count, const std::vector<int>& second, int second_count);

// Hubert and Arabie's adjusted Rand index: 1 for identical partitions up to
// relabelling, about 0 for independent ones. 1 when both put every edge in one class.
double AdjustedRandIndex(const Contingency& c);

// Mutual information over the arithmetic mean of the two entropies (0..1);
// 1 when both entropies are 0.
double NormalizedMutualInformation(const Contingency& c);

// Mutual information in bits.
double MutualInformationBits(const Contingency& c);

struct Relabelling {
  // second_to_first[b]: the first labelling's class that the second's class b maps to.
  std::vector<int> second_to_first;
  bool one_to_one = true;  // false: the counts differ and each class maps to its largest overlap
  double agreement = 0;    // share of edges on which the mapped labels agree
};

// With equal counts, the one-to-one map with the most agreeing edges (every
// permutation is tried: G is small; ties go to the first in lexicographic order).
// With different counts, each of the second's classes maps to the first's class
// it overlaps most (many-to-one).
Relabelling BestRelabelling(const Contingency& c);

}  // namespace modescope
