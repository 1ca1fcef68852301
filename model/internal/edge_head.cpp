#include "model/internal/edge_head.h"

#include <algorithm>

#include "model/internal/mode_choice_rows.h"

namespace modescope::internal {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

// FC(4 -> K) with its weight transposed to [4, K], so that every loop below runs
// over contiguous K-long rows and vectorises (this file is built with -fopenmp-simd).
template <typename T>
struct Embed {
  const T* w[4];
  const T* bias;
};

template <typename T>
Embed<T> EmbedOf(const torch::Tensor& wt, const torch::Tensor& bias, int64_t k) {
  const T* p = wt.data_ptr<T>();
  return {{p, p + k, p + 2 * k, p + 3 * k}, bias.data_ptr<T>()};
}

// By value, not std::max: in an `omp simd` loop GCC 12 privatises the temporary that
// std::max's reference binds to and then vectorises nothing (-fopt-info-vec).
template <typename T>
[[gnu::always_inline]] inline T Relu(T v) {
  return v > T(0) ? v : T(0);
}

// Pre-activations a[begin, end) of one edge with features x[4].
template <typename T>
[[gnu::always_inline]] inline void PreActivation(const Embed<T>& m, const T* x, int64_t begin, int64_t end, T* a) {
  const T x0 = x[0], x1 = x[1], x2 = x[2], x3 = x[3];
  const T *w0 = m.w[0], *w1 = m.w[1], *w2 = m.w[2], *w3 = m.w[3], *b = m.bias;
#pragma omp simd
  for (int64_t i = begin; i < end; ++i) a[i] = b[i] + x0 * w0[i] + x1 * w1[i] + x2 * w2[i] + x3 * w3[i];
}

// The weight gradient of FC(4 -> K) for one edge's pre-activation gradient da over [begin, end).
template <typename T>
[[gnu::always_inline]] inline void AccumulateEmbedGrad(const T* x, const T* da, int64_t begin, int64_t end, int64_t k, T* dwt, T* db) {
  const T x0 = x[0], x1 = x[1], x2 = x[2], x3 = x[3];
  T *d0 = dwt, *d1 = dwt + k, *d2 = dwt + 2 * k, *d3 = dwt + 3 * k;
#pragma omp simd
  for (int64_t i = begin; i < end; ++i) {
    d0[i] += da[i] * x0;
    d1[i] += da[i] * x1;
    d2[i] += da[i] * x2;
    d3[i] += da[i] * x3;
    db[i] += da[i];
  }
}

// The four loops over edges. x [E, 4], wt [4, K], b [K]; K = G * R.

// score_g = ws . ReLU(a_g) + bias for each mode of one edge, from its pre-activations a.
template <typename T>
[[gnu::always_inline]] inline void ModeScoresOf(const T* a, const T* ws, int64_t modes, int64_t r, T bias, T* scores) {
  for (int64_t g = 0; g < modes; ++g) {
    const T* ag = a + g * r;
    T acc = 0;
#pragma omp simd reduction(+ : acc)
    for (int64_t j = 0; j < r; ++j) acc += Relu(ag[j]) * ws[j];
    scores[g] = acc + bias;
  }
}

template <typename T>
[[gnu::always_inline]] inline void ScoresForward(const torch::Tensor& x, const torch::Tensor& wt, const torch::Tensor& b, const torch::Tensor& ws,
                   int64_t modes, torch::Tensor& scores) {
  const int64_t e = x.size(0), k = wt.size(1), r = k / modes;
  const auto m = EmbedOf<T>(wt, b, k);
  const T *px = x.data_ptr<T>(), *pw = ws.data_ptr<T>();
  T* out = scores.data_ptr<T>();
  std::vector<T> a(k);
  for (int64_t i = 0; i < e; ++i) {
    PreActivation(m, px + 4 * i, 0, k, a.data());
    ModeScoresOf(a.data(), pw, modes, r, T(0), out + i * modes);
  }
}

// The weight gradient of FC(4 -> K) for a block of kEdgeBlock edges at once: x [kEdgeBlock, 4],
// da [kEdgeBlock, K]. Each output element is read and written once per block, not once per edge:
// edge by edge, those loads and stores bounded the loop.
constexpr int kEdgeBlock = 8;

template <typename T>
[[gnu::always_inline]] inline void AccumulateEmbedGradBlock(const T* x, const T* da, int64_t k, T* dwt, T* db) {
  T *d0 = dwt, *d1 = dwt + k, *d2 = dwt + 2 * k, *d3 = dwt + 3 * k;
#pragma omp simd
  for (int64_t i = 0; i < k; ++i) {
    T s0 = 0, s1 = 0, s2 = 0, s3 = 0, sb = 0;
    for (int e = 0; e < kEdgeBlock; ++e) {
      const T v = da[e * k + i];
      s0 += v * x[4 * e];
      s1 += v * x[4 * e + 1];
      s2 += v * x[4 * e + 2];
      s3 += v * x[4 * e + 3];
      sb += v;
    }
    d0[i] += s0;
    d1[i] += s1;
    d2[i] += s2;
    d3[i] += s3;
    db[i] += sb;
  }
}

// The edges in blocks of kEdgeBlock: edge_grad(i, da_i) writes edge i's pre-activation
// gradient da_i [K]; each block's weight gradient is then accumulated at once. The
// callers' lambdas are always_inline: a lambda is not one of the target_clones, and out
// of line it ran the baseline build (1.4x slower training, measured).
template <typename T, typename F>
[[gnu::always_inline]] inline void ForEdgeBlocks(int64_t e, int64_t k, const T* px, T* pdwt, T* pdb, F edge_grad) {
  std::vector<T> da(kEdgeBlock * k), xb(4 * kEdgeBlock);
  for (int64_t begin = 0; begin < e; begin += kEdgeBlock) {
    const int64_t count = std::min<int64_t>(kEdgeBlock, e - begin);
    for (int64_t n = 0; n < kEdgeBlock; ++n) {
      T* dan = da.data() + n * k;
      if (n >= count) {  // the last block's missing edges add nothing
        std::fill(dan, dan + k, T(0));
        std::fill(xb.begin() + 4 * n, xb.begin() + 4 * n + 4, T(0));
        continue;
      }
      std::copy(px + 4 * (begin + n), px + 4 * (begin + n) + 4, xb.begin() + 4 * n);
      edge_grad(begin + n, dan);
    }
    AccumulateEmbedGradBlock(xb.data(), da.data(), k, pdwt, pdb);
  }
}

template <typename T>
[[gnu::always_inline]] inline void ScoresBackward(const torch::Tensor& x, const torch::Tensor& wt, const torch::Tensor& b, const torch::Tensor& ws,
                    int64_t modes, const torch::Tensor& ds, torch::Tensor& dwt, torch::Tensor& db, torch::Tensor& dws) {
  const int64_t e = x.size(0), k = wt.size(1), r = k / modes;
  const auto m = EmbedOf<T>(wt, b, k);
  const T *px = x.data_ptr<T>(), *pw = ws.data_ptr<T>(), *pds = ds.data_ptr<T>();
  T *pdwt = dwt.data_ptr<T>(), *pdb = db.data_ptr<T>(), *pdws = dws.data_ptr<T>();
  std::vector<T> a(k);
  ForEdgeBlocks(e, k, px, pdwt, pdb, [&](int64_t i, T* dan) __attribute__((always_inline)) {
    PreActivation(m, px + 4 * i, 0, k, a.data());
    for (int64_t g = 0; g < modes; ++g) {
      const T d = pds[i * modes + g];
      const T* ag = a.data() + g * r;
      T* dag = dan + g * r;
#pragma omp simd
      for (int64_t j = 0; j < r; ++j) {
        const bool on = ag[j] > 0;
        pdws[j] += on ? d * ag[j] : T(0);
        dag[j] = on ? d * pw[j] : T(0);
      }
    }
  });
}

// The gate of step 6 for one edge: G_hat = FC(G -> R)(chosen) = bias + sum_g chosen_g W^T_g,
// with pwt the pattern weight transposed to [G, R].
template <typename T>
[[gnu::always_inline]] inline void PatternGate(const T* pwt, const T* pb, const T* c, int64_t modes, int64_t r, T* gate) {
#pragma omp simd
  for (int64_t j = 0; j < r; ++j) gate[j] = pb[j];
  for (int64_t g = 0; g < modes; ++g) {
    const T w = c[g];
    if (w == 0) continue;
    const T* pg = pwt + g * r;
#pragma omp simd
    for (int64_t j = 0; j < r; ++j) gate[j] += w * pg[j];
  }
}

// s = sum_g c_g ReLU(a_g), the chosen slice of one edge from its pre-activations a
// (only the modes with c_g != 0 are read).
template <typename T>
[[gnu::always_inline]] inline void ChosenSliceOf(const T* a, const T* c, int64_t modes, int64_t r, T* s) {
  std::fill(s, s + r, T(0));
  for (int64_t g = 0; g < modes; ++g) {
    const T w = c[g];
    if (w == 0) continue;  // one-hot modes: only the chosen slice
    const T* ag = a + g * r;
#pragma omp simd
    for (int64_t j = 0; j < r; ++j) s[j] += w * Relu(ag[j]);
  }
}

// eta_row += G_hat * s for one edge, G_hat the pattern gate of its chosen modes c.
template <typename T>
[[gnu::always_inline]] inline void AddGatedSlice(const T* pwt, const T* pb, const T* c, int64_t modes, int64_t r,
                                                 const T* s, T* gate, T* eta_row) {
  PatternGate(pwt, pb, c, modes, r, gate);
#pragma omp simd
  for (int64_t j = 0; j < r; ++j) eta_row[j] += gate[j] * s[j];
}

template <typename T>
[[gnu::always_inline]] inline void SliceForward(const torch::Tensor& x, const torch::Tensor& wt, const torch::Tensor& b, const torch::Tensor& c,
                  const torch::Tensor& pwt, const torch::Tensor& pb, const torch::Tensor& row_of_edge,
                  torch::Tensor& slice, torch::Tensor& eta) {
  const int64_t e = x.size(0), k = wt.size(1), modes = c.size(1), r = k / modes;
  const auto m = EmbedOf<T>(wt, b, k);
  const T *px = x.data_ptr<T>(), *pc = c.data_ptr<T>(), *ppw = pwt.data_ptr<T>(), *ppb = pb.data_ptr<T>();
  const int64_t* row = row_of_edge.data_ptr<int64_t>();
  T *out = slice.data_ptr<T>(), *peta = eta.data_ptr<T>();
  std::vector<T> a(k), gate(r);
  for (int64_t i = 0; i < e; ++i) {
    const T* ce = pc + i * modes;
    for (int64_t g = 0; g < modes; ++g)  // one-hot modes: only the chosen slice's pre-activations
      if (ce[g] != 0) PreActivation(m, px + 4 * i, g * r, (g + 1) * r, a.data());
    // The slice row is zeroed here, in cache, rather than by a pass over all [E, R] before.
    ChosenSliceOf(a.data(), ce, modes, r, out + i * r);
    AddGatedSlice(ppw, ppb, ce, modes, r, out + i * r, gate.data(), peta + row[i] * r);
  }
}

// One edge's share of step 6's backward: its slice s and gate recomputed from the
// pre-activations a, then d_s = d_slice + d_eta * gate (the slice's whole gradient),
// d_gate = d_eta * slice into the gate's weights, and d chosen_g = d_s . ReLU(a_g) + d_gate . W_g.
template <typename T>
[[gnu::always_inline]] inline void SliceAndGateBackward(const T* a, const T* ce, const T* dsi, const T* dti,
                                                        const T* ppw, const T* ppb, int64_t modes, int64_t r, T* s,
                                                        T* gate, T* d_s, T* d_gate, T* pdpw, T* pdpb, T* dchosen) {
  ChosenSliceOf(a, ce, modes, r, s);
  PatternGate(ppw, ppb, ce, modes, r, gate);
#pragma omp simd
  for (int64_t j = 0; j < r; ++j) {
    d_s[j] = dsi[j] + dti[j] * gate[j];
    d_gate[j] = dti[j] * s[j];
    pdpb[j] += d_gate[j];
  }
  for (int64_t g = 0; g < modes; ++g) {
    const T* ag = a + g * r;
    const T* pg = ppw + g * r;
    T acc = 0;
#pragma omp simd reduction(+ : acc)
    for (int64_t j = 0; j < r; ++j) acc += d_s[j] * Relu(ag[j]) + d_gate[j] * pg[j];
    dchosen[g] = acc;
    if (ce[g] == 0) continue;
    T* dpg = pdpw + g * r;
#pragma omp simd
    for (int64_t j = 0; j < r; ++j) dpg[j] += ce[g] * d_gate[j];
  }
}

// ds [E, R]: the slice's gradient; d_eta [rows, R]: eta's, of which row_of_edge gives each edge's term its row.
template <typename T>
[[gnu::always_inline]] inline void SliceBackward(const torch::Tensor& x, const torch::Tensor& wt, const torch::Tensor& b, const torch::Tensor& c,
                   const torch::Tensor& pwt, const torch::Tensor& pb, const torch::Tensor& row_of_edge,
                   const torch::Tensor& ds, const torch::Tensor& d_eta, torch::Tensor& dwt, torch::Tensor& db, torch::Tensor& dpwt, torch::Tensor& dpb, torch::Tensor& dchosen) {
  const int64_t e = x.size(0), k = wt.size(1), modes = c.size(1), r = k / modes;
  const auto m = EmbedOf<T>(wt, b, k);
  const T *px = x.data_ptr<T>(), *pc = c.data_ptr<T>(), *pds = ds.data_ptr<T>(), *pdt = d_eta.data_ptr<T>();
  const int64_t* row = row_of_edge.data_ptr<int64_t>();
  const T *ppw = pwt.data_ptr<T>(), *ppb = pb.data_ptr<T>();
  T *pdwt = dwt.data_ptr<T>(), *pdb = db.data_ptr<T>(), *pdc = dchosen.data_ptr<T>();
  T *pdpw = dpwt.data_ptr<T>(), *pdpb = dpb.data_ptr<T>();
  std::vector<T> a(k), da(k), s(r), gate(r), d_s(r), d_gate(r);
  for (int64_t i = 0; i < e; ++i) {
    // Every mode's slice is needed: the straight-through gradient reaches all of chosen's entries.
    PreActivation(m, px + 4 * i, 0, k, a.data());
    const T *ce = pc + i * modes, *dsi = pds + i * r, *dti = pdt + row[i] * r;
    SliceAndGateBackward(a.data(), ce, dsi, dti, ppw, ppb, modes, r, s.data(), gate.data(), d_s.data(), d_gate.data(),
                         pdpw, pdpb, pdc + i * modes);
    for (int64_t g = 0; g < modes; ++g) {
      const T w = ce[g];
      if (w == 0) continue;
      const T* ag = a.data() + g * r;
      T* dag = da.data() + g * r;
#pragma omp simd
      for (int64_t j = 0; j < r; ++j) dag[j] = ag[j] > 0 ? w * d_s[j] : T(0);
      AccumulateEmbedGrad(px + 4 * i, da.data(), g * r, (g + 1) * r, k, pdwt, pdb);
    }
  }
}

// Training's steps 2-6 for every edge, forward (edge_head.h, EdgeHeadForTraining): the
// pre-activations once per edge for the scores, step 4's draw and the chosen slice.
struct HeadTensors {
  torch::Tensor x, wt, b, ws, pwt, pb, row;  // features, FC(4 -> K)^T, bias, score weight, gate^T, gate bias, rows
};

template <typename T>
[[gnu::always_inline]] inline void HeadForward(const HeadTensors& h, int64_t modes, T score_bias, T tau,
                                               const torch::Tensor& noise, torch::Tensor& log_p, torch::Tensor& p,
                                               torch::Tensor& soft, torch::Tensor& chosen, torch::Tensor& slice,
                                               torch::Tensor& eta) {
  const int64_t e = h.x.size(0), k = h.wt.size(1), r = k / modes;
  const auto m = EmbedOf<T>(h.wt, h.b, k);
  const T *px = h.x.data_ptr<T>(), *pw = h.ws.data_ptr<T>(), *ppw = h.pwt.data_ptr<T>(), *ppb = h.pb.data_ptr<T>();
  const T* pn = noise.data_ptr<T>();
  const int64_t* row = h.row.data_ptr<int64_t>();
  T *plp = log_p.data_ptr<T>(), *pp = p.data_ptr<T>(), *pso = soft.data_ptr<T>(), *pc = chosen.data_ptr<T>();
  T *out = slice.data_ptr<T>(), *peta = eta.data_ptr<T>();
  std::vector<T> a(k), scores(modes), gate(r);
  for (int64_t i = 0; i < e; ++i) {
    PreActivation(m, px + 4 * i, 0, k, a.data());
    ModeScoresOf(a.data(), pw, modes, r, score_bias, scores.data());
    const int64_t o = i * modes;
    ChooseRow(modes, tau, scores.data(), pn + o, plp + o, pp + o, pso + o, pc + o);
    ChosenSliceOf(a.data(), pc + o, modes, r, out + i * r);
    AddGatedSlice(ppw, ppb, pc + o, modes, r, out + i * r, gate.data(), peta + row[i] * r);
  }
}

// The gradients the backward writes: FC(4 -> K)^T and bias, score weight and bias, gate^T and bias.
struct HeadGrads {
  torch::Tensor dwt, db, dws, dsb, dpwt, dpb;
};

// d_log_p and d_chosen may be undefined (no gradient); d_slice [E, R] and d_eta [rows, R] are given.
template <typename T>
[[gnu::always_inline]] inline void HeadBackward(const HeadTensors& h, int64_t modes, T tau, const torch::Tensor& p,
                                                const torch::Tensor& soft, const torch::Tensor& chosen,
                                                const torch::Tensor& d_log_p, const torch::Tensor& d_chosen,
                                                const torch::Tensor& d_slice, const torch::Tensor& d_eta, HeadGrads& out) {
  const int64_t e = h.x.size(0), k = h.wt.size(1), r = k / modes;
  const auto m = EmbedOf<T>(h.wt, h.b, k);
  const T *px = h.x.data_ptr<T>(), *pw = h.ws.data_ptr<T>(), *ppw = h.pwt.data_ptr<T>(), *ppb = h.pb.data_ptr<T>();
  const int64_t* row = h.row.data_ptr<int64_t>();
  const T *pp = p.data_ptr<T>(), *pso = soft.data_ptr<T>(), *pc = chosen.data_ptr<T>();
  const T* pdl = d_log_p.defined() ? d_log_p.data_ptr<T>() : nullptr;
  const T* pdc = d_chosen.defined() ? d_chosen.data_ptr<T>() : nullptr;
  const T *pds = d_slice.data_ptr<T>(), *pdeta = d_eta.data_ptr<T>();
  T *pdwt = out.dwt.data_ptr<T>(), *pdb = out.db.data_ptr<T>(), *pdws = out.dws.data_ptr<T>();
  T *pdsb = out.dsb.data_ptr<T>(), *pdpw = out.dpwt.data_ptr<T>(), *pdpb = out.dpb.data_ptr<T>();
  std::vector<T> a(k), s(r), gate(r), d_s(r), d_gate(r), dchosen(modes), dscores(modes);
  ForEdgeBlocks(e, k, px, pdwt, pdb, [&](int64_t i, T* dan) __attribute__((always_inline)) {
    const int64_t o = i * modes;
    PreActivation(m, px + 4 * i, 0, k, a.data());
    const T *ce = pc + o, *dsi = pds + i * r, *dti = pdeta + row[i] * r;
    SliceAndGateBackward(a.data(), ce, dsi, dti, ppw, ppb, modes, r, s.data(), gate.data(), d_s.data(), d_gate.data(),
                         pdpw, pdpb, dchosen.data());
    if (pdc)
      for (int64_t g = 0; g < modes; ++g) dchosen[g] += pdc[o + g];
    ChooseRowBackward(modes, tau, pp + o, pso + o, dchosen.data(), pdl ? pdl + o : nullptr, dscores.data());
    for (int64_t g = 0; g < modes; ++g) {
      const T d = dscores[g], w = ce[g];
      pdsb[0] += d;
      const T* ag = a.data() + g * r;
      T* dag = dan + g * r;
#pragma omp simd
      for (int64_t j = 0; j < r; ++j) {
        const bool on = ag[j] > 0;
        pdws[j] += on ? d * ag[j] : T(0);
        dag[j] = on ? w * d_s[j] + d * pw[j] : T(0);
      }
    }
  });
}

// The float kernels (training's dtype) are built once per instruction set and
// picked at load time. The x86-64 baseline, all the binary may assume of its
// machine, ran them slower than the ATen layer; the AVX-512 clone about 3x faster.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MODESCOPE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define MODESCOPE_CLONES
#endif

MODESCOPE_CLONES void ScoresForwardF(const torch::Tensor& x, const torch::Tensor& wt, const torch::Tensor& b,
                                     const torch::Tensor& ws, int64_t modes, torch::Tensor& scores) {
  ScoresForward<float>(x, wt, b, ws, modes, scores);
}
MODESCOPE_CLONES void ScoresBackwardF(const torch::Tensor& x, const torch::Tensor& wt, const torch::Tensor& b,
                                      const torch::Tensor& ws, int64_t modes, const torch::Tensor& ds,
                                      torch::Tensor& dwt, torch::Tensor& db, torch::Tensor& dws) {
  ScoresBackward<float>(x, wt, b, ws, modes, ds, dwt, db, dws);
}
MODESCOPE_CLONES void SliceForwardF(const torch::Tensor& x, const torch::Tensor& wt, const torch::Tensor& b,
                                    const torch::Tensor& c, const torch::Tensor& pwt, const torch::Tensor& pb,
                                    const torch::Tensor& row_of_edge, torch::Tensor& slice, torch::Tensor& eta) {
  SliceForward<float>(x, wt, b, c, pwt, pb, row_of_edge, slice, eta);
}
MODESCOPE_CLONES void SliceBackwardF(const torch::Tensor& x, const torch::Tensor& wt, const torch::Tensor& b,
                                     const torch::Tensor& c, const torch::Tensor& pwt, const torch::Tensor& pb,
                                     const torch::Tensor& row_of_edge, const torch::Tensor& ds,
                                     const torch::Tensor& d_eta, torch::Tensor& dwt, torch::Tensor& db,
                                     torch::Tensor& dpwt, torch::Tensor& dpb, torch::Tensor& dchosen) {
  SliceBackward<float>(x, wt, b, c, pwt, pb, row_of_edge, ds, d_eta, dwt, db, dpwt, dpb, dchosen);
}

MODESCOPE_CLONES void HeadForwardF(const HeadTensors& h, int64_t modes, float score_bias, float tau,
                                   const torch::Tensor& noise, torch::Tensor& log_p, torch::Tensor& p,
                                   torch::Tensor& soft, torch::Tensor& chosen, torch::Tensor& slice,
                                   torch::Tensor& eta) {
  HeadForward<float>(h, modes, score_bias, tau, noise, log_p, p, soft, chosen, slice, eta);
}
MODESCOPE_CLONES void HeadBackwardF(const HeadTensors& h, int64_t modes, float tau, const torch::Tensor& p,
                                    const torch::Tensor& soft, const torch::Tensor& chosen,
                                    const torch::Tensor& d_log_p, const torch::Tensor& d_chosen,
                                    const torch::Tensor& d_slice, const torch::Tensor& d_eta, HeadGrads& out) {
  HeadBackward<float>(h, modes, tau, p, soft, chosen, d_log_p, d_chosen, d_slice, d_eta, out);
}

// The pattern gate FC(G -> R): weight [R, G], bias [R].
void CheckPatternGate(const torch::Tensor& weight, const torch::Tensor& bias, int64_t r, int64_t modes) {
  TORCH_CHECK(weight.dim() == 2 && weight.size(0) == r && weight.size(1) == modes && bias.dim() == 1 &&
                  bias.size(0) == r,
              "the pattern gate must be FC(G -> R)");
}

// row_of_edge [E] of indices into eta's rows, contiguous; checked, since the kernels write eta by them.
torch::Tensor CheckedRows(const torch::Tensor& row_of_edge, int64_t e, int64_t rows) {
  TORCH_CHECK(row_of_edge.dim() == 1 && row_of_edge.size(0) == e && row_of_edge.scalar_type() == torch::kLong,
              "row_of_edge must be [E] indices");
  auto row = row_of_edge.contiguous();
  const int64_t* pr = row.data_ptr<int64_t>();
  TORCH_CHECK(std::all_of(pr, pr + e, [&](int64_t i) { return i >= 0 && i < rows; }), "row_of_edge out of range");
  return row;
}

void CheckEmbed(const torch::Tensor& features, const torch::Tensor& weight, const torch::Tensor& bias) {
  TORCH_CHECK(features.dim() == 2 && features.size(1) == 4, "edge features must be [E, 4]");
  TORCH_CHECK(weight.dim() == 2 && weight.size(1) == 4 && bias.dim() == 1 && bias.size(0) == weight.size(0),
              "edge embedding must be FC(4 -> K)");
}

struct ModeScoresFn : torch::autograd::Function<ModeScoresFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& features, const torch::Tensor& weight,
                               const torch::Tensor& bias, const torch::Tensor& score_weight, int64_t modes) {
    CheckEmbed(features, weight, bias);
    const int64_t e = features.size(0), k = weight.size(0), r = k / modes;
    TORCH_CHECK(r * modes == k && score_weight.dim() == 1 && score_weight.size(0) == r,
                "score weight must be [R] with G * R = K");
    auto x = features.contiguous(), wt = weight.t().contiguous(), b = bias.contiguous(), ws = score_weight.contiguous();
    ctx->save_for_backward({x, wt, b, ws});
    auto scores = torch::empty({e, modes}, x.options());
    if (x.scalar_type() == torch::kFloat) ScoresForwardF(x, wt, b, ws, modes, scores);
    else AT_DISPATCH_FLOATING_TYPES(x.scalar_type(), "ModeScores", [&] { ScoresForward<scalar_t>(x, wt, b, ws, modes, scores); });
    return scores;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const auto &x = saved[0], &wt = saved[1], &b = saved[2], &ws = saved[3];
    const int64_t k = wt.size(1), r = ws.size(0), modes = k / r;
    auto ds = grads[0].contiguous();
    auto dwt = torch::zeros({4, k}, x.options()), db = torch::zeros({k}, x.options());
    auto dws = torch::zeros({r}, x.options());
    if (x.scalar_type() == torch::kFloat) ScoresBackwardF(x, wt, b, ws, modes, ds, dwt, db, dws);
    else AT_DISPATCH_FLOATING_TYPES(x.scalar_type(), "ModeScoresBackward",
                                    [&] { ScoresBackward<scalar_t>(x, wt, b, ws, modes, ds, dwt, db, dws); });
    return {torch::Tensor(), dwt.t().contiguous(), db, dws, torch::Tensor()};
  }
};

struct ChosenSliceFn : torch::autograd::Function<ChosenSliceFn> {
  static tensor_list forward(AutogradContext* ctx, const torch::Tensor& features, const torch::Tensor& weight,
                             const torch::Tensor& bias, const torch::Tensor& chosen, const torch::Tensor& pattern_weight,
                             const torch::Tensor& pattern_bias, const torch::Tensor& row_of_edge, int64_t rows) {
    CheckEmbed(features, weight, bias);
    const int64_t e = features.size(0), k = weight.size(0), modes = chosen.size(1), r = k / modes;
    TORCH_CHECK(chosen.dim() == 2 && chosen.size(0) == e && r * modes == k, "chosen must be [E, G] with G * R = K");
    CheckPatternGate(pattern_weight, pattern_bias, r, modes);
    auto row = CheckedRows(row_of_edge, e, rows);
    auto x = features.contiguous(), wt = weight.t().contiguous(), b = bias.contiguous(), c = chosen.contiguous();
    auto pwt = pattern_weight.t().contiguous(), pb = pattern_bias.contiguous();
    ctx->save_for_backward({x, wt, b, c, pwt, pb, row});
    ctx->saved_data["rows"] = rows;
    auto slice = torch::empty({e, r}, x.options()), eta = torch::zeros({rows, r}, x.options());
    if (x.scalar_type() == torch::kFloat) SliceForwardF(x, wt, b, c, pwt, pb, row, slice, eta);
    else AT_DISPATCH_FLOATING_TYPES(x.scalar_type(), "ChosenSlice",
                                    [&] { SliceForward<scalar_t>(x, wt, b, c, pwt, pb, row, slice, eta); });
    return {slice, eta};
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const auto &x = saved[0], &wt = saved[1], &b = saved[2], &c = saved[3], &pwt = saved[4], &pb = saved[5],
               &row = saved[6];
    const int64_t e = x.size(0), k = wt.size(1), modes = c.size(1), r = k / modes;
    // Either output may be unused (v3 has no social loss on the slice).
    auto ds = grads[0].defined() ? grads[0].contiguous() : torch::zeros({e, r}, x.options());
    auto d_eta = grads[1].defined() ? grads[1].contiguous()
                                    : torch::zeros({ctx->saved_data["rows"].toInt(), r}, x.options());
    auto dwt = torch::zeros({4, k}, x.options()), db = torch::zeros({k}, x.options());
    auto dpwt = torch::zeros({modes, r}, x.options()), dpb = torch::zeros({r}, x.options());
    auto dchosen = torch::empty({e, modes}, x.options());
    if (x.scalar_type() == torch::kFloat) SliceBackwardF(x, wt, b, c, pwt, pb, row, ds, d_eta, dwt, db, dpwt, dpb, dchosen);
    else AT_DISPATCH_FLOATING_TYPES(x.scalar_type(), "ChosenSliceBackward", [&] {
      SliceBackward<scalar_t>(x, wt, b, c, pwt, pb, row, ds, d_eta, dwt, db, dpwt, dpb, dchosen);
    });
    return {torch::Tensor(), dwt.t().contiguous(), db, dchosen, dpwt.t().contiguous(), dpb, torch::Tensor(),
            torch::Tensor()};
  }
};

struct EdgeHeadFn : torch::autograd::Function<EdgeHeadFn> {
  static tensor_list forward(AutogradContext* ctx, const torch::Tensor& features, const torch::Tensor& weight,
                             const torch::Tensor& bias, const torch::Tensor& score_weight,
                             const torch::Tensor& score_bias, const torch::Tensor& pattern_weight,
                             const torch::Tensor& pattern_bias, const torch::Tensor& noise, double tau,
                             const torch::Tensor& row_of_edge, int64_t rows) {
    CheckEmbed(features, weight, bias);
    const int64_t e = features.size(0), k = weight.size(0), modes = pattern_weight.size(1), r = k / modes;
    TORCH_CHECK(r * modes == k && score_weight.dim() == 1 && score_weight.size(0) == r && score_bias.numel() == 1,
                "the score must be FC(R -> 1) with G * R = K");
    CheckPatternGate(pattern_weight, pattern_bias, r, modes);
    TORCH_CHECK(noise.dim() == 2 && noise.size(0) == e && noise.size(1) == modes, "noise must be [E, G]");
    HeadTensors h{features.contiguous(), weight.t().contiguous(), bias.contiguous(), score_weight.contiguous(),
                  pattern_weight.t().contiguous(), pattern_bias.contiguous(), CheckedRows(row_of_edge, e, rows)};
    auto opt = h.x.options();
    auto log_p = torch::empty({e, modes}, opt), p = torch::empty({e, modes}, opt), soft = torch::empty({e, modes}, opt);
    auto chosen = torch::empty({e, modes}, opt), slice = torch::empty({e, r}, opt), eta = torch::zeros({rows, r}, opt);
    auto n = noise.contiguous();
    const double sb = score_bias.item<double>();
    if (h.x.scalar_type() == torch::kFloat)
      HeadForwardF(h, modes, static_cast<float>(sb), static_cast<float>(tau), n, log_p, p, soft, chosen, slice, eta);
    else AT_DISPATCH_FLOATING_TYPES(h.x.scalar_type(), "EdgeHead", [&] {
      HeadForward<scalar_t>(h, modes, static_cast<scalar_t>(sb), static_cast<scalar_t>(tau), n, log_p, p, soft,
                            chosen, slice, eta);
    });
    ctx->save_for_backward({h.x, h.wt, h.b, h.ws, h.pwt, h.pb, h.row, p, soft, chosen});
    ctx->saved_data["tau"] = tau;
    ctx->saved_data["rows"] = rows;
    return {log_p, chosen, slice, eta};
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    HeadTensors h{saved[0], saved[1], saved[2], saved[3], saved[4], saved[5], saved[6]};
    const auto &p = saved[7], &soft = saved[8], &chosen = saved[9];
    const double tau = ctx->saved_data["tau"].toDouble();
    const int64_t e = h.x.size(0), k = h.wt.size(1), modes = chosen.size(1), r = k / modes;
    auto opt = h.x.options();
    auto contiguous_or_undefined = [](const torch::Tensor& t) { return t.defined() ? t.contiguous() : t; };
    auto d_log_p = contiguous_or_undefined(grads[0]), d_chosen = contiguous_or_undefined(grads[1]);
    auto d_slice = grads[2].defined() ? grads[2].contiguous() : torch::zeros({e, r}, opt);
    auto d_eta = grads[3].defined() ? grads[3].contiguous() : torch::zeros({ctx->saved_data["rows"].toInt(), r}, opt);
    HeadGrads g{torch::zeros({4, k}, opt), torch::zeros({k}, opt),     torch::zeros({r}, opt),
                torch::zeros({1}, opt),    torch::zeros({modes, r}, opt), torch::zeros({r}, opt)};
    if (h.x.scalar_type() == torch::kFloat)
      HeadBackwardF(h, modes, static_cast<float>(tau), p, soft, chosen, d_log_p, d_chosen, d_slice, d_eta, g);
    else AT_DISPATCH_FLOATING_TYPES(h.x.scalar_type(), "EdgeHeadBackward", [&] {
      HeadBackward<scalar_t>(h, modes, static_cast<scalar_t>(tau), p, soft, chosen, d_log_p, d_chosen, d_slice,
                             d_eta, g);
    });
    return {torch::Tensor(), g.dwt.t().contiguous(), g.db, g.dws, g.dsb, g.dpwt.t().contiguous(), g.dpb,
            torch::Tensor(), torch::Tensor(), torch::Tensor(), torch::Tensor()};
  }
};

}  // namespace

torch::Tensor ModeScores(const torch::Tensor& features, const EdgeEmbedWeights& embed,
                         const torch::Tensor& score_weight, int64_t modes) {
  return ModeScoresFn::apply(features, embed.weight, embed.bias, score_weight, modes);
}

ChosenSliceAndEta ChosenSliceAndPatternEta(const torch::Tensor& features, const EdgeEmbedWeights& embed,
                                           const torch::Tensor& chosen, const PatternGateWeights& pattern,
                                           const torch::Tensor& row_of_edge, int64_t rows) {
  auto out = ChosenSliceFn::apply(features, embed.weight, embed.bias, chosen, pattern.weight, pattern.bias,
                                  row_of_edge, rows);
  return {out[0], out[1]};
}

EdgeHeadOutput EdgeHeadForTraining(const torch::Tensor& features, const EdgeEmbedWeights& embed,
                                   const torch::Tensor& score_weight, const torch::Tensor& score_bias,
                                   const PatternGateWeights& pattern, const torch::Tensor& noise, double tau,
                                   const torch::Tensor& row_of_edge, int64_t rows) {
  auto out = EdgeHeadFn::apply(features, embed.weight, embed.bias, score_weight, score_bias, pattern.weight,
                               pattern.bias, noise, tau, row_of_edge, rows);
  return {out[0], out[1], out[2], out[3]};
}

}  // namespace modescope::internal
