#include "model/predictor.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <map>
#include <sstream>

#include "base/atomic_file.h"
#include "base/digest.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "model/internal/coding_rate.h"
#include "model/internal/predictor_impl.h"

namespace modescope {

namespace {
constexpr int kFormatVersion = 1;
constexpr const char* kMagicKey = "modescope_format";
constexpr const char* kDigestKey = "payload_sha256";
}  // namespace

Predictor::Predictor(const ModelOptions& options, uint64_t seed) : impl_(std::make_unique<Impl>()) {
  options.Check();
  impl_->options = options;
  impl_->info.format_version = kFormatVersion;
  torch::manual_seed(seed);  // LibTorch's initialisers draw from its default generator
  impl_->net = internal::ModeNetwork(options);
  impl_->net->eval();
}

Predictor::Predictor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Predictor::~Predictor() = default;
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;

const ModelOptions& Predictor::Options() const { return impl_->options; }
const CheckpointInfo& Predictor::Info() const { return impl_->info; }
void Predictor::SetInfo(const CheckpointInfo& info) {
  impl_->info = info;
  impl_->info.format_version = kFormatVersion;
}

void Predictor::SetSampleSigmaScale(double scale) {
  ModelOptions checked = impl_->options;  // a bad scale leaves the model as it was
  checked.sample_sigma_scale = scale;
  checked.Check();
  impl_->options = checked;
  impl_->net->set_sample_sigma_scale(scale);
}

void Predictor::SetModeOrder(const std::vector<int>& order) {
  ModelOptions checked = impl_->options;
  checked.mode_order = order;
  checked.Check();
  impl_->options = checked;  // only reports read it: the network keeps its own order
}

namespace {

// The digest of what a checkpoint means: its options, its info and every
// parameter and buffer (name, type, shape, bytes), so that a damaged byte of the
// payload shows wherever the archive keeps it. torch's zip reader checks no CRC.
std::string PayloadDigest(internal::ModeNetwork& net, const ModelOptions& o, const CheckpointInfo& info) {
  Sha256 h;
  h.Update(std::string("modescope checkpoint payload 1\n"));
  h.Update(o.ToJson() + "\n" + info.train_set + "\n" + info.train_checksum + "\n" + std::to_string(info.epoch) + "\n" +
           info.command + "\n");
  h.Update(&info.val_ade, sizeof info.val_ade);
  // Only where there were ranks, so that every single-process checkpoint keeps its digest.
  if (info.world_size > 1) h.Update("world_size " + std::to_string(info.world_size) + "\n");
  // Likewise only where recorded, so that checkpoints from before provenance keep theirs.
  if (!info.provenance.empty()) h.Update("provenance " + info.provenance + "\n");
  std::map<std::string, torch::Tensor> named;
  for (const auto& p : net->named_parameters(true)) named[p.key()] = p.value();
  for (const auto& b : net->named_buffers(true)) named["buffer " + b.key()] = b.value();
  for (const auto& [name, t] : named) {
    const torch::Tensor c = t.detach().contiguous();
    std::string head = name + "\n" + std::string(c10::toString(c.scalar_type()));
    for (int64_t d : c.sizes()) head += "," + std::to_string(d);
    h.Update(head + "\n");
    h.Update(c.data_ptr(), c.numel() * c.element_size());
  }
  return h.HexDigest();
}

}  // namespace

std::string Predictor::WeightsDigest() const {
  Sha256 sha;
  for (const auto& p : impl_->net->parameters()) {
    auto c = p.detach().contiguous();
    sha.Update(c.data_ptr(), c.numel() * c.element_size());
  }
  return sha.HexDigest();
}

void Predictor::Save(const std::string& path) const {
  torch::serialize::OutputArchive archive;
  archive.write(kMagicKey, c10::IValue(static_cast<int64_t>(kFormatVersion)));
  archive.write("options", c10::IValue(impl_->options.ToJson()));
  archive.write("train_set", c10::IValue(impl_->info.train_set));
  archive.write("train_checksum", c10::IValue(impl_->info.train_checksum));
  archive.write("epoch", c10::IValue(static_cast<int64_t>(impl_->info.epoch)));
  archive.write("val_ade", c10::IValue(impl_->info.val_ade));
  archive.write("command", c10::IValue(impl_->info.command));
  if (impl_->info.world_size > 1) archive.write("world_size", c10::IValue(static_cast<int64_t>(impl_->info.world_size)));
  if (!impl_->info.provenance.empty()) archive.write("provenance", c10::IValue(impl_->info.provenance));
  archive.write(kDigestKey, c10::IValue(PayloadDigest(impl_->net, impl_->options, impl_->info)));
  torch::serialize::OutputArchive weights;
  impl_->net->save(weights);
  archive.write("weights", weights);
  // Serialised to memory, not to the file name: torch names the archive's
  // folder after the file, which would put the temporary name inside it.
  std::ostringstream bytes;
  try {
    archive.save_to(bytes);
  } catch (const c10::Error&) {
    throw UserError(path + ": cannot serialise the checkpoint");
  }
  WriteFileAtomically(path, bytes.str());
}

Predictor Predictor::Load(const std::string& path) {
  std::error_code ec;
  CheckUser(std::filesystem::is_regular_file(path, ec), path + ": no such checkpoint file");
  const std::string bytes = ReadWholeFile(path, "the checkpoint");
  CheckUser(bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == 'K', path + ": not a modescope checkpoint (not a zip archive)");
  const std::string damaged = path + ": damaged checkpoint (truncated or corrupt; it cannot be trusted)";
  auto impl = std::make_unique<Impl>();
  std::string stored_digest;
  try {
    torch::serialize::InputArchive archive;
    try {
      archive.load_from(bytes.data(), bytes.size());
    } catch (const c10::Error&) {
      throw UserError(path + ": not a readable modescope checkpoint (truncated or corrupt)");
    }
    c10::IValue v;
    CheckUser(archive.try_read(kMagicKey, v) && v.isInt(), path + ": not a modescope checkpoint (no format version)");
    CheckUser(v.toInt() == kFormatVersion, path + ": checkpoint format version " + std::to_string(v.toInt()) +
                                               ", this modescope reads version " + std::to_string(kFormatVersion));
    auto read_string = [&](const char* key) {
      c10::IValue s;
      CheckUser(archive.try_read(key, s) && s.isString(), path + ": checkpoint lacks \"" + std::string(key) + "\"");
      return s.toStringRef();
    };
    impl->options = ModelOptions::FromJson(read_string("options"), path);
    impl->info.format_version = kFormatVersion;
    impl->info.train_set = read_string("train_set");
    impl->info.train_checksum = read_string("train_checksum");
    impl->info.command = read_string("command");
    c10::IValue epoch, val, digest, world, provenance;
    if (archive.try_read("world_size", world) && world.isInt()) impl->info.world_size = static_cast<int>(world.toInt());
    if (archive.try_read("provenance", provenance)) {
      CheckUser(provenance.isString(), damaged);
      impl->info.provenance = provenance.toStringRef();
    }
    if (archive.try_read("epoch", epoch) && epoch.isInt()) impl->info.epoch = static_cast<int>(epoch.toInt());
    if (archive.try_read("val_ade", val) && val.isDouble()) impl->info.val_ade = val.toDouble();
    if (archive.try_read(kDigestKey, digest)) {
      CheckUser(digest.isString(), damaged);
      stored_digest = digest.toStringRef();
    }
    impl->net = internal::ModeNetwork(impl->options);
    try {
      torch::serialize::InputArchive weights;
      CheckUser(archive.try_read("weights", weights), path + ": checkpoint lacks weights");
      impl->net->load(weights);
    } catch (const c10::Error&) {
      throw UserError(path + ": checkpoint weights do not match its options (corrupt file)");
    }
  } catch (const UserError&) {
    throw;
  } catch (const std::exception&) {
    // torch's readers throw c10::Error, TorchScript's its own errors, and a damaged
    // size in the options can ask for more memory than there is: all mean damage.
    throw UserError(damaged);
  }
  if (stored_digest.empty()) {
    // Saved before checkpoints carried a digest: loaded, but nothing vouches for it.
    std::fprintf(stderr, "modescope: warning: %s: unverified checkpoint (no payload digest; re-save it with "
                         "`modescope order-modes` or `calibrate --out` to add one)\n", path.c_str());
  } else {
    CheckUser(stored_digest == PayloadDigest(impl->net, impl->options, impl->info),
              path + ": damaged checkpoint (its SHA-256 payload digest does not match: altered or corrupt)");
    impl->info.verified = true;
  }
  impl->info.payload_digest = stored_digest;
  impl->net->eval();
  return Predictor(std::move(impl));
}

namespace {

// Positions and offsets of the given agents as float tensors [N, 2].
std::pair<torch::Tensor, torch::Tensor> PositionsAndOffsets(const std::vector<Eigen::Vector2d>& pos_m,
                                                            const std::vector<Eigen::Vector2d>& offset_m) {
  const int64_t n = static_cast<int64_t>(pos_m.size());
  auto pos = torch::empty({n, 2});
  auto off = torch::empty({n, 2});
  auto pp = pos.accessor<float, 2>();
  auto po = off.accessor<float, 2>();
  for (int64_t i = 0; i < n; ++i) {
    for (int xy = 0; xy < 2; ++xy) {
      pp[i][xy] = static_cast<float>(pos_m[i][xy]);
      po[i][xy] = static_cast<float>(offset_m[i][xy]);
    }
  }
  return {pos, off};
}

// The pairs' agent and neighbour indices [P] each; throws UserError, naming `who`, for a pair
// out of range among `agents` or of an agent with itself.
std::pair<torch::Tensor, torch::Tensor> PairIndices(const std::vector<std::pair<int, int>>& pairs, size_t agents,
                                                    const char* who) {
  const int64_t n = static_cast<int64_t>(pairs.size());
  auto pi = torch::empty({n}, torch::kInt64), pj = torch::empty({n}, torch::kInt64);
  int64_t* a = pi.data_ptr<int64_t>();
  int64_t* b = pj.data_ptr<int64_t>();
  for (int64_t k = 0; k < n; ++k) {
    CheckUser(pairs[k].first >= 0 && pairs[k].second >= 0 && pairs[k].first < static_cast<int>(agents) &&
                  pairs[k].second < static_cast<int>(agents) && pairs[k].first != pairs[k].second,
              std::string(who) + ": pair " + std::to_string(k) + " is out of range");
    a[k] = pairs[k].first;
    b[k] = pairs[k].second;
  }
  return {pi, pj};
}

// Mode distributions of the edges (pair_i[k], pair_j[k]) that pass `rule`.
std::vector<EdgeMode> ModesOfCandidates(internal::ModeNetwork& net, const ModelOptions& o,
                                        const std::vector<Eigen::Vector2d>& pos_m,
                                        const std::vector<Eigen::Vector2d>& offset_m, const torch::Tensor& pair_i,
                                        const torch::Tensor& pair_j, const Neighborhood& rule) {
  CheckUser(pos_m.size() == offset_m.size(), "EdgeModes: positions and offsets differ in count");
  std::vector<EdgeMode> result;
  if (pos_m.size() < 2 || pair_i.size(0) == 0 || !o.UsesModes()) return result;
  torch::NoGradGuard no_grad;
  const int64_t n = static_cast<int64_t>(pos_m.size());
  const auto [pos, off] = PositionsAndOffsets(pos_m, offset_m);
  auto edges = internal::EdgesOverSteps(pos, pair_i, pair_j, torch::Tensor(), rule);
  const int64_t e = edges.agent.size(0);
  if (e == 0) return result;
  auto gen = internal::MakeGenerator(0);
  auto s = net->Social(internal::EdgeFeatures(edges, pos, off, o.edge_frame), edges.agent, n, /*training=*/false,
                       internal::ModePick::kArgmax, gen);
  auto probs = s.log_p.exp().contiguous();
  auto agent = edges.agent.accessor<int64_t, 1>();
  auto neighbor = edges.neighbor.accessor<int64_t, 1>();
  const float* p = probs.data_ptr<float>();
  result.reserve(e);
  for (int64_t k = 0; k < e; ++k) {
    EdgeMode m;
    m.agent = static_cast<int>(agent[k]);
    m.neighbor = static_cast<int>(neighbor[k]);
    m.probs.resize(o.modes);
    for (int g = 0; g < o.modes; ++g) m.probs[g] = p[k * o.modes + o.NetworkMode(g)];
    m.mode = static_cast<int>(std::max_element(m.probs.begin(), m.probs.end()) - m.probs.begin());
    result.push_back(std::move(m));
  }
  return result;
}

}  // namespace

std::vector<EdgeMode> Predictor::EdgeModes(const std::vector<Eigen::Vector2d>& pos_m,
                                           const std::vector<Eigen::Vector2d>& offset_m,
                                           const Neighborhood* rule) const {
  internal::Batch all;
  all.first_agent = {0, static_cast<int>(pos_m.size())};
  internal::MakePairs(all);
  return ModesOfCandidates(impl_->net, impl_->options, pos_m, offset_m, all.pair_i, all.pair_j,
                           rule ? *rule : impl_->options.neighborhood);
}

std::vector<EdgeMode> Predictor::EdgeModesOnPairs(const std::vector<Eigen::Vector2d>& pos_m,
                                                  const std::vector<Eigen::Vector2d>& offset_m,
                                                  const std::vector<std::pair<int, int>>& pairs) const {
  const auto [pi, pj] = PairIndices(pairs, pos_m.size(), "EdgeModesOnPairs");
  Neighborhood all;
  all.kind = NeighborhoodKind::kAll;
  return ModesOfCandidates(impl_->net, impl_->options, pos_m, offset_m, pi, pj, all);
}

Eigen::MatrixXf Predictor::ModeSlices(const std::vector<Eigen::Vector2d>& pos_m,
                                      const std::vector<Eigen::Vector2d>& offset_m,
                                      const std::vector<std::pair<int, int>>& pairs) const {
  const ModelOptions& o = impl_->options;
  CheckUser(pos_m.size() == offset_m.size(), "ModeSlices: positions and offsets differ in count");
  const int64_t e = static_cast<int64_t>(pairs.size());
  if (!o.UsesModes() || e == 0) return {};
  torch::NoGradGuard no_grad;
  const auto [pos, off] = PositionsAndOffsets(pos_m, offset_m);
  internal::Edges edges;
  std::tie(edges.agent, edges.neighbor) = PairIndices(pairs, pos_m.size(), "ModeSlices");
  edges.step = torch::zeros({e}, torch::kInt64);
  auto slices = impl_->net->Slices(internal::EdgeFeatures(edges, pos, off, o.edge_frame)).contiguous();  // [E, G, R]
  const int g = o.modes, r = o.mode_dim;
  Eigen::MatrixXf out(e, g * r);
  const float* p = slices.data_ptr<float>();
  for (int64_t k = 0; k < e; ++k)
    for (int m = 0; m < g; ++m)
      for (int c = 0; c < r; ++c) out(k, m * r + c) = p[(k * g + o.NetworkMode(m)) * r + c];
  return out;
}

namespace {

// The per-step edges of a batch from a rule on each window's agents.
internal::Edges EdgesFromRule(const EdgeRule& rule, const torch::Tensor& pos, const std::vector<int>& first_agent) {
  auto p = pos.contiguous();
  const float* xy = p.data_ptr<float>();
  std::vector<int64_t> agent, neighbor;
  for (size_t w = 0; w + 1 < first_agent.size(); ++w) {
    const int a0 = first_agent[w], n = first_agent[w + 1] - a0;
    std::vector<Eigen::Vector2d> here(n);
    for (int a = 0; a < n; ++a) here[a] = {xy[(a0 + a) * 2], xy[(a0 + a) * 2 + 1]};
    for (const auto& [i, j] : rule(here)) {
      CheckUser(i >= 0 && j >= 0 && i < n && j < n && i != j, "edge rule: pair out of range");
      agent.push_back(a0 + i);
      neighbor.push_back(a0 + j);
    }
  }
  const auto e = static_cast<int64_t>(agent.size());
  internal::Edges edges;
  edges.agent = torch::from_blob(agent.data(), {e}, torch::kInt64).clone();
  edges.neighbor = torch::from_blob(neighbor.data(), {e}, torch::kInt64).clone();
  edges.step = torch::zeros({e}, torch::kInt64);
  return edges;
}

}  // namespace


std::vector<Futures> Predictor::Sample(const std::vector<const Window*>& windows, int k, uint64_t seed,
                                       const EdgeRule& edge_rule, SingleForecast single) const {
  CheckUser(k >= 1, "--k: expected at least 1 sample, got " + std::to_string(k));
  const ModelOptions& o = impl_->options;
  for (const Window* w : windows) {
    CheckUser(w->num_steps >= o.window.obs_steps, "sample: window shorter than the model's observation");
  }
  torch::NoGradGuard no_grad;
  auto gen = internal::MakeGenerator(seed);
  internal::Batch b = internal::MakeBatch(windows);
  if (edge_rule) {
    b.edges_at = [&edge_rule](const torch::Tensor& pos, const std::vector<int>& first_agent) {
      return EdgesFromRule(edge_rule, pos, first_agent);
    };
  }
  auto& net = impl_->net;
  auto [h, c] = net->Encode(b, internal::ModePick::kArgmax, gen);
  // The point rollout comes first, so the samples' draws are the same whichever single forecast is asked for.
  auto most_likely = net->Rollout(b, h, c, /*sampled=*/false, internal::ModePick::kArgmax, gen,
                                  single == SingleForecast::kMixtureMean)
                         .contiguous();
  internal::Batch rb = internal::Repeat(b, k);
  torch::Tensor log_density;
  auto samples = net->Rollout(rb, h.repeat({k, 1}), c.repeat({k, 1}), /*sampled=*/true, internal::ModePick::kArgmax, gen,
                              false, &log_density)
                     .contiguous();  // [k*N, pred, 2]
  log_density = log_density.to(torch::kFloat).contiguous();  // [k*N]
  const float* pl = log_density.data_ptr<float>();
  const int64_t n = b.NumAgents(), pred = o.window.pred_steps;
  const float* ps = samples.data_ptr<float>();
  const float* pm = most_likely.data_ptr<float>();
  std::vector<Futures> out;
  for (size_t wi = 0; wi < windows.size(); ++wi) {
    Futures f;
    f.k = k;
    f.agents = windows[wi]->NumAgents();
    f.pred_steps = static_cast<int>(pred);
    const int64_t a0 = b.first_agent[wi];
    f.most_likely_m.assign(pm + a0 * pred * 2, pm + (a0 + f.agents) * pred * 2);
    f.pos_m.reserve(static_cast<size_t>(k) * f.agents * pred * 2);
    for (int s = 0; s < k; ++s) {
      const float* base = ps + (s * n + a0) * pred * 2;
      f.pos_m.insert(f.pos_m.end(), base, base + f.agents * pred * 2);
      f.log_density.insert(f.log_density.end(), pl + s * n + a0, pl + s * n + a0 + f.agents);
    }
    if (single != SingleForecast::kMode && single != SingleForecast::kMixtureMean)
      f.most_likely_m = SingleForecastFromSamples(f, single);
    out.push_back(std::move(f));
  }
  return out;
}


}  // namespace modescope

