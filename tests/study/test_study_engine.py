"""A study through GNU parallel (scripts/study.sh) and the Slurm job array (scripts/study.slurm) on the
same study file: three short trainings, one killed midway, `run` again finishes it from its checkpoint,
and its weights equal an uninterrupted run's. MODESCOPE names the built binary (set by CTest)."""
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "scripts" / "study.sh"
SLURM = ROOT / "scripts" / "study.slurm"
BINARY = os.environ.get("MODESCOPE", str(ROOT / "build" / "viewer" / "modescope"))
ENV = dict(os.environ, OPENBLAS_NUM_THREADS="1")


def train_line(out, seed):
    return (f"{BINARY} train --set hotel --epochs 4 --max-windows 48 --val-k 2 --seed {seed} "
            f"--out {out} --resume 2> {out}.err")


def weights(checkpoint):
    info = subprocess.run([BINARY, "info", str(checkpoint), "--json"], capture_output=True, text=True, check=True)
    return json.loads(info.stdout)["weights_sha256"]


def status(study):
    out = subprocess.run([str(STUDY), "status", str(study)], capture_output=True, text=True, check=True).stdout
    return [line.split(" ", 2)[0] for line in out.splitlines()]


def epochs_logged(run):
    log = run / "train.log"
    if not log.exists():
        return 0
    return sum(1 for line in log.read_text().splitlines() if line[:1].isdigit())


def test_a_killed_job_resumes_from_its_checkpoint_and_ends_as_an_uninterrupted_run(tmp_path):
    assert Path(BINARY).exists(), BINARY
    runs = [tmp_path / f"run{k}" for k in (1, 2, 3)]
    study = tmp_path / "study.txt"
    study.write_text("# three short trainings\n\n" + "".join(train_line(r, k) + "\n" for k, r in enumerate(runs, 1)))
    assert subprocess.run([str(STUDY), "count", str(study)], capture_output=True, text=True).stdout.strip() == "3"
    assert status(study) == ["waiting"] * 3

    # One job at a time; job 2 is killed (SIGKILL, as a lost machine) once its first epoch is on disk.
    engine = subprocess.Popen([str(STUDY), "run", str(study), "-j", "1"], cwd=ROOT, env=ENV,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    killed = False
    deadline = time.time() + 120
    while engine.poll() is None and time.time() < deadline:
        if not killed and epochs_logged(runs[1]) >= 1:
            pids = subprocess.run(["pgrep", "-f", "--", f"--out {runs[1]} "], capture_output=True, text=True).stdout.split()
            for pid in pids:
                os.kill(int(pid), signal.SIGKILL)
            killed = bool(pids)
        time.sleep(0.01)
    output = engine.communicate(timeout=60)[0]
    assert killed, output
    assert engine.returncode != 0  # parallel's exit status: one job failed
    assert 1 <= epochs_logged(runs[1]) < 4
    assert status(study) == ["done", "failed", "done"]
    first_done = (runs[0] / "last.pt").stat().st_mtime_ns, (runs[2] / "last.pt").stat().st_mtime_ns

    # Again: only the killed job runs, from its checkpoint.
    again = subprocess.run([str(STUDY), "run", str(study), "-j", "1"], cwd=ROOT, env=ENV, capture_output=True, text=True)
    assert again.returncode == 0, again.stdout + again.stderr
    assert status(study) == ["done"] * 3
    assert ((runs[0] / "last.pt").stat().st_mtime_ns, (runs[2] / "last.pt").stat().st_mtime_ns) == first_done
    assert "# resumed after epoch" in (runs[1] / "train.log").read_text()
    assert epochs_logged(runs[1]) == 4
    joblog = [row.split("\t") for row in (Path(str(study) + ".joblog")).read_text().splitlines()[1:]]
    assert [int(row[0]) for row in joblog].count(2) == 2 and len(joblog) == 4

    # The same training uninterrupted: the same weights, last and best.
    reference = tmp_path / "reference"
    subprocess.run(train_line(reference, 2), shell=True, cwd=ROOT, env=ENV, check=True)
    assert weights(runs[1] / "last.pt") == weights(reference / "last.pt")
    assert weights(runs[1] / "best.pt") == weights(reference / "best.pt")


def test_the_slurm_array_runs_the_study_files_lines(tmp_path):
    assert subprocess.run(["bash", "-n", str(SLURM)]).returncode == 0
    assert subprocess.run(["bash", "-n", str(STUDY)]).returncode == 0
    study = tmp_path / "study.txt"
    lines = ["echo one", "echo 'two words'", "echo three"]
    study.write_text("# a comment\n" + lines[0] + "\n\n" + "\n".join(lines[1:]) + "\n")
    count = int(subprocess.run([str(STUDY), "count", str(study)], capture_output=True, text=True).stdout)
    assert count == 3
    for task in range(1, count + 1):
        env = dict(ENV, SLURM_ARRAY_TASK_ID=str(task), STUDY_DRY_RUN="1")
        dry = subprocess.run(["bash", str(SLURM), str(study)], env=env, capture_output=True, text=True)
        assert dry.returncode == 0 and dry.stdout == lines[task - 1] + "\n"
        ran = subprocess.run(["bash", str(SLURM), str(study)], env=dict(ENV, SLURM_ARRAY_TASK_ID=str(task)),
                             capture_output=True, text=True)
        assert ran.stdout == ["one", "two words", "three"][task - 1] + "\n"
    beyond = subprocess.run(["bash", str(SLURM), str(study)], env=dict(ENV, SLURM_ARRAY_TASK_ID="4"),
                            capture_output=True, text=True)
    assert beyond.returncode == 2 and f"{study} has no line 4" in beyond.stderr
    unset = subprocess.run(["bash", str(SLURM), str(study)], env={k: v for k, v in ENV.items() if k != "SLURM_ARRAY_TASK_ID"},
                           capture_output=True, text=True)
    assert unset.returncode != 0 and "not a job-array task" in unset.stderr


def test_the_expanded_study_is_sets_by_seeds_by_settings_and_errors_are_one_line(tmp_path):
    out = subprocess.run([str(STUDY), "expand", "s45", "bin/ms", "null null-nce", "zara1 hotel", "1 2"],
                         capture_output=True, text=True, check=True).stdout.splitlines()
    assert len(out) == 8
    assert out[0] == "MODESCOPE=bin/ms STUDY=s45 scripts/social_study.sh train null 1 zara1"
    assert out[-1] == "MODESCOPE=bin/ms STUDY=s45 scripts/social_study.sh train null-nce 2 hotel"
    missing = subprocess.run([str(STUDY), "run", str(tmp_path / "none.txt")], capture_output=True, text=True)
    assert missing.returncode == 2 and missing.stderr.strip() == f"study.sh: {tmp_path / 'none.txt'}: no such study file"
