#include "viewer/mode_table_file.h"

#include "base/atomic_file.h"
#include "base/user_error.h"
#include "viewer/mode_flags.h"

namespace modescope {

void ModeTableJob::Check() const {
  CheckUser(!data.empty() && !out.empty(), "modes: --data and --out are required");
  CheckUser(models.empty() != source.reference_fit.empty(), "modes: give --model FILE or --reference TRAIN (not both)");
  CheckUser(source.reference_modes >= 1, "--reference-modes: expected at least 1");
  CheckUser(format == "csv" || format == "jsonl", "--format: expected csv or jsonl, got \"" + format + "\"");
  CheckUser(min_agreement >= 0 && min_agreement <= 1, "--min-agreement: expected a share in [0, 1]");
  CheckUser(min_agreement == 0 || models.size() >= 2, "--min-agreement: needs several --model runs");
  relation.Check();
}

void WriteModeTable(ModeTableJob job) {
  job.Check();
  AtomicFile file(job.out);  // streamed: a scene's rows can outgrow memory
  const bool consensus = job.models.size() >= 2, csv = job.format == "csv";
  ColumnTable<ModeRow> columns;  // known once the mode count is
  bool header = false;
  auto on_modes = [&](int m) { columns = ModeTableColumns(m, consensus); };
  auto write = [&](const ModeRow& r) {
    if (!header && csv) file.stream() << CsvHeader(columns);
    header = true;
    if (consensus && r.agreement < job.min_agreement) return;
    file.stream() << (csv ? CsvLine(columns, r) : JsonLine(columns, r));
  };
  if (consensus) {
    StreamConsensusModeRows(
        job.data, SourcesOf(job.source, job.models), job.relation, job.scene, on_modes,
        [&](const ModeConsensus& c) { PrintConsensus(c, job.models); }, write, ScenesProgress);
  } else {
    if (!job.models.empty()) job.source.model_path = job.models[0];
    StreamModeRows(job.data, job.source, job.relation, job.scene, on_modes, write, ScenesProgress);
  }
  if (!header && csv) file.stream() << CsvHeader(columns);
  file.Commit();
}

}  // namespace modescope
