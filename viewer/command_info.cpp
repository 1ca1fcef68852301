// `info`: what a checkpoint is and what made it: options, training, provenance, digests.
// `--version`: what this binary is, and the numerical path it runs on here.
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "base/build_info.h"
#include "base/user_error.h"
#include "model/numerics.h"
#include "model/predictor.h"
#include "model/provenance.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"

namespace modescope {

namespace {

// The --epochs of a training command line, or 0 when it does not say (the default then applied).
int EpochsOfCommand(const std::string& command) {
  std::smatch m;
  if (std::regex_search(command, m, std::regex("--epochs[ =]([0-9]+)"))) return std::stoi(m[1]);
  return 0;
}

nlohmann::ordered_json ProvenanceJson(const std::string& recorded) {
  if (recorded.empty()) return "not recorded";
  return nlohmann::ordered_json::parse(recorded);
}

// What `info --json` prints.
nlohmann::ordered_json InfoJson(const Predictor& model, const std::string& model_path, int epochs) {
  const CheckpointInfo& info = model.Info();
  nlohmann::ordered_json j;
  j["file"] = model_path;
  j["format_version"] = info.format_version;
  j["options"] = nlohmann::ordered_json::parse(model.Options().ToJson());
  j["training"] = {{"set", info.train_set},
                   {"train_checksum", info.train_checksum},
                   {"command", info.command},
                   {"epochs", epochs > 0 ? nlohmann::ordered_json(epochs) : nlohmann::ordered_json("not recorded")},
                   {"epoch", info.epoch},
                   {"val_ade", info.val_ade},
                   {"world_size", info.world_size}};
  j["provenance"] = ProvenanceJson(info.provenance);
  j["payload_sha256"] = info.payload_digest.empty() ? nlohmann::ordered_json("not recorded") : nlohmann::ordered_json(info.payload_digest);
  j["verified"] = info.verified;
  j["weights_sha256"] = model.WeightsDigest();
  return j;
}

}  // namespace

int RunInfo(int argc, char** argv) {
  cxxopts::Options opts("modescope info",
                        "What a checkpoint is and what made it: its options, its training (epochs, the epoch it holds, "
                        "val ADE), its provenance (binary, libraries, numerical path, CPU, command, data files' SHA-256) "
                        "and its digests. Checkpoints from before provenance say \"not recorded\".");
  std::string model_path;
  opts.add_options()
      ("model", "checkpoint (or give it as the first argument)", cxxopts::value(model_path))
      ("json", "print JSON")
      ("files", "list every data file's SHA-256 (text output)")
      ("h,help", "show this help");
  opts.parse_positional({"model"});
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {"modescope info assets/models/zara1-v1.pt", "modescope info runs/hotel/best.pt --json"}))
    return 0;
  CheckUser(!model_path.empty(), "info: give a checkpoint (modescope info MODEL)");
  const Predictor model = Predictor::Load(model_path);
  const CheckpointInfo& info = model.Info();
  // The planned epochs are the latest process's (a resumed run may extend them); checkpoints from
  // before provenance record only the first command, which a resumption may have overruled.
  const int epochs = info.provenance.empty() ? 0 : EpochsOfCommand(ProvenanceFromJson(info.provenance, model_path).command);
  if (args.count("json")) {
    std::cout << InfoJson(model, model_path, epochs).dump(2) << "\n";
    return 0;
  }
  std::printf("%s\n", model_path.c_str());
  const ModelOptions& mo = model.Options();
  std::string null_mode;
  for (int k = 0; mo.null_mode && k < mo.modes; ++k)
    if (mo.NetworkMode(k) == mo.NullNetworkMode()) null_mode = ", mode " + std::to_string(k + 1) + " the null mode";
  std::printf("  variant: %s, %d modes%s (options: %s)\n", Name(mo.variant), mo.modes, null_mode.c_str(),
              mo.ToJson().c_str());
  std::printf("training\n  set: %s (training files' SHA-256 %s)\n", info.train_set.c_str(), info.train_checksum.c_str());
  std::printf("  command: %s\n", info.command.empty() ? "not recorded" : info.command.c_str());
  std::printf("  epochs: %s; this checkpoint holds epoch %d, val ADE %.4f%s\n",
              epochs > 0 ? std::to_string(epochs).c_str() : "not recorded", info.epoch, info.val_ade,
              info.world_size > 1 ? (", trained by " + std::to_string(info.world_size) + " ranks").c_str() : "");
  std::printf("provenance\n%s", info.provenance.empty() ? "  not recorded (saved before checkpoints carried it)\n"
                                                        : DescribeProvenance(ProvenanceFromJson(info.provenance, model_path),
                                                                             args.count("files") > 0).c_str());
  std::printf("digests\n  payload SHA-256: %s (%s)\n  weights SHA-256: %s\n",
              info.payload_digest.empty() ? "not recorded" : info.payload_digest.c_str(),
              info.verified ? "verified" : "unverified", model.WeightsDigest().c_str());
  return 0;
}

int PrintVersion() {
  const BuildInfo b = ThisBuild();
  const NumericsReport n = CurrentNumerics();
  std::printf("modescope %s\n", VersionLine(b).c_str());
  std::printf("  built by %s, %s, flags \"%s\"\n", b.compiler.c_str(), b.build_type.c_str(), b.flags.c_str());
  std::printf("  LibTorch %s\n  OpenBLAS %s\n", LibTorchVersion().c_str(), n.openblas_config.c_str());
  std::printf("  numerics %s: OpenBLAS core %s, ATen %s, AVX-512 kernels %s\n  CPU %s\n", n.path.c_str(),
              n.openblas_core.c_str(), n.aten_capability.c_str(), n.avx512_kernels ? "on" : "off", n.cpu.c_str());
  return 0;
}

}  // namespace modescope
