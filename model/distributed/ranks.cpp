#include "model/distributed/ranks.h"

#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#include <glog/logging.h>

#include <chrono>
#include <sstream>
#include <thread>
#include <vector>

#include "base/user_error.h"

namespace modescope {

namespace {

const char* const kFingerprintKey = "modescope/fingerprint/";
const char* const kCheckedKey = "modescope/checked";

// One line of an exception from c10d or Gloo: c10::Error's what() carries a backtrace.
std::string ReasonOf(const std::exception& e) {
  std::string text = e.what();
  if (const auto* c10 = dynamic_cast<const c10::Error*>(&e)) text = c10->what_without_backtrace();
  const size_t end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

// The one line every rank gives when a collective or the store fails under it.
UserError LostContact(int rank, const std::exception& e, const std::string& then = "") {
  return UserError("rank " + std::to_string(rank) + ": lost contact with the other ranks (" + ReasonOf(e) + ")" + then);
}

struct HostPort {
  std::string host;
  uint16_t port = 0;
};

HostPort ParseMaster(const std::string& master) {
  const size_t colon = master.rfind(':');
  CheckUser(colon != std::string::npos && colon > 0 && colon + 1 < master.size(),
            "--master: expected HOST:PORT, got '" + master + "'");
  HostPort hp{master.substr(0, colon), 0};
  const std::string port = master.substr(colon + 1);
  CheckUser(port.find_first_not_of("0123456789") == std::string::npos && port.size() <= 5 && std::stoi(port) >= 1 &&
                std::stoi(port) <= 65535,
            "--master: expected a port from 1 to 65535, got '" + port + "'");
  hp.port = static_cast<uint16_t>(std::stoi(port));
  return hp;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

void RankOptions::Check() const {
  CheckUser(world_size >= 1, "--world-size: expected at least 1, got " + std::to_string(world_size));
  CheckUser(rank >= 0 && rank < world_size, "--rank: expected 0 to " + std::to_string(world_size - 1) +
                                                " for --world-size " + std::to_string(world_size) + ", got " +
                                                std::to_string(rank));
  if (world_size > 1) {
    CheckUser(!master.empty() || !store_file.empty(), "--world-size: a run across machines needs --master HOST:PORT");
    if (store_file.empty()) ParseMaster(master);
  }
}

struct Ranks::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

Ranks::Ranks(const RankOptions& o)
    : impl_(std::make_unique<Impl>()), rank_(o.rank), size_(o.world_size), timed_(o.timed) {
  o.Check();
  // c10d and Gloo log every failed bind and retry to stderr through glog; a failure that
  // matters reaches the user once, as the UserError below.
  FLAGS_minloglevel = google::GLOG_FATAL;
  const std::string who = "rank " + std::to_string(o.rank) + ": ";
  std::string address;
  if (!o.store_file.empty()) {
    impl_->store = c10::make_intrusive<c10d::FileStore>(o.store_file, o.world_size);
    address = o.bind.empty() ? "127.0.0.1" : o.bind;  // a local run stays on the loopback address
  } else {
    const HostPort master = ParseMaster(o.master);
    c10d::TCPStoreOptions so;
    so.port = master.port;
    so.isServer = o.rank == 0;
    so.numWorkers = static_cast<size_t>(o.world_size);
    so.waitWorkers = false;  // the process group's rendezvous waits for them
    so.timeout = std::chrono::seconds(o.join_timeout_s);
    try {
      impl_->store = c10::make_intrusive<c10d::TCPStore>(master.host, so);
    } catch (const std::exception& e) {
      const std::string reason = ReasonOf(e);
      if (o.rank == 0 && reason.find("in use") != std::string::npos)
        throw UserError(who + "cannot open the store on port " + std::to_string(master.port) + ": the port is in use");
      throw UserError(who + (o.rank == 0 ? "cannot open the store on port " + std::to_string(master.port) + ": "
                                         : "cannot reach the store at " + o.master + ": ") + reason);
    }
    // Rank 0 is the master host itself; the others use the address their hostname resolves to.
    address = !o.bind.empty() ? o.bind : o.rank == 0 ? master.host : "";
  }
  auto options = c10d::ProcessGroupGloo::Options::create(std::chrono::seconds(o.collective_timeout_s));
  options->threads = 1;  // one collective at a time; the cores train
  try {
    options->devices.push_back(address.empty() ? c10d::ProcessGroupGloo::createDefaultDevice()
                                               : c10d::ProcessGroupGloo::createDeviceForHostname(address));
  } catch (const std::exception& e) {
    throw UserError(who + "--bind: cannot use the address '" + address + "': " + ReasonOf(e));
  }
  try {
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, o.rank, o.world_size, options);
  } catch (const std::exception& e) {
    throw UserError(who + "the " + std::to_string(o.world_size) + " ranks did not all connect within " +
                    std::to_string(o.join_timeout_s) + " s: " + ReasonOf(e));
  }
}

Ranks::~Ranks() = default;

void Ranks::Timed(const std::function<void()>& collective, double bytes) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  try {
    if (timed_) impl_->group->barrier()->wait();
    const auto t1 = Clock::now();
    collective();
    const auto t2 = Clock::now();
    timing_.wait_s += std::chrono::duration<double>(t1 - t0).count();
    timing_.comm_s += std::chrono::duration<double>(t2 - t1).count();
  } catch (const std::exception& e) {
    throw LostContact(rank_, e, "; the run stops");
  }
  ++timing_.collectives;
  timing_.bytes += bytes;
}

void Ranks::SumInPlace(torch::Tensor& t) {
  std::vector<at::Tensor> tensors{t};
  Timed([&] { impl_->group->allreduce(tensors)->wait(); }, static_cast<double>(t.numel() * t.element_size()));
}

std::function<void()> Ranks::StartSum(torch::Tensor& t) {
  auto tensors = std::make_shared<std::vector<at::Tensor>>(std::vector<at::Tensor>{t});
  c10::intrusive_ptr<c10d::Work> work;
  try {
    work = impl_->group->allreduce(*tensors);
  } catch (const std::exception& e) {
    throw LostContact(rank_, e, "; the run stops");
  }
  const double bytes = static_cast<double>(t.numel() * t.element_size());
  return [this, work, tensors, bytes] { Timed([&] { work->wait(); }, bytes); };
}

std::vector<torch::Tensor> Ranks::Gather(const torch::Tensor& t) {
  std::vector<at::Tensor> in{t.contiguous()};
  std::vector<std::vector<at::Tensor>> out(1);
  for (int q = 0; q < size_; ++q) out[0].push_back(torch::empty_like(in[0]));
  Timed([&] { impl_->group->allgather(out, in)->wait(); }, static_cast<double>(t.numel() * t.element_size()));
  return out[0];
}

void Ranks::CheckSameEverywhere(const std::string& fingerprint) {
  auto& store = *impl_->store;
  std::string mismatch;
  try {
    store.set(kFingerprintKey + std::to_string(rank_), std::vector<uint8_t>(fingerprint.begin(), fingerprint.end()));
    const std::vector<std::string> mine = Lines(fingerprint);
    for (int q = 0; q < size_ && mismatch.empty(); ++q) {
      const std::vector<uint8_t> bytes = store.get(kFingerprintKey + std::to_string(q));
      const std::vector<std::string> theirs = Lines(std::string(bytes.begin(), bytes.end()));
      for (size_t i = 0; i < std::max(mine.size(), theirs.size()); ++i) {
        const std::string a = i < mine.size() ? mine[i] : "(nothing)", b = i < theirs.size() ? theirs[i] : "(nothing)";
        if (a == b) continue;
        mismatch = "rank " + std::to_string(rank_) + " has " + a + " but rank " + std::to_string(q) + " has " + b;
        break;
      }
    }
  } catch (const std::exception& e) {
    throw LostContact(rank_, e);
  }
  // Nobody leaves before everyone has compared, since rank 0 may be the store's server.
  // A rank that has found a mismatch reports it even if the store is gone by then.
  try {
    store.add(kCheckedKey, 1);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (store.add(kCheckedKey, 0) < size_ && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } catch (const std::exception& e) {
    if (mismatch.empty()) throw LostContact(rank_, e);
  }
  CheckUser(mismatch.empty(), mismatch + "; every rank must run the same options on the same data");
}

}  // namespace modescope
