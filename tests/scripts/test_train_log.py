"""scripts/train_log.py: a training log's columns by name, for the scripts that read it."""
import os
import subprocess

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "train_log.py")
HEADER = "epoch,mdn,social,grad_norm,val_ade,val_fde,seconds,best,val_single_ade,val_single_fde\n"


def run(*args):
    return subprocess.run(["/usr/bin/python3", SCRIPT, *args], capture_output=True, text=True)


def test_columns_by_name_skip_the_comment_lines(tmp_path):
    log = tmp_path / "train.log"
    log.write_text("# provenance: {}\n" + HEADER + "1,-1.6392,-5.34505,21.79,0.3459,0.5904,35.1,1,0.49,1.07\n"
                   "# resumed after epoch 1: {}\n2,-1.86,-6.02,19.2,0.3518,0.6379,36.8,0,0.49,1.07\n")
    out = run(str(log), "mdn", "social", "val_ade", "val_fde")
    assert out.returncode == 0 and out.stdout == "-1.6392,-5.34505,0.3459,0.5904\n-1.86,-6.02,0.3518,0.6379\n"
    # What compare_outputs.sh keeps: every column but seconds and the single forecast's, with the header.
    out = run(str(log), "--header", "epoch", "mdn", "social", "grad_norm", "val_ade", "val_fde", "best")
    assert out.stdout.splitlines()[0] == "epoch,mdn,social,grad_norm,val_ade,val_fde,best"
    assert out.stdout.splitlines()[2] == "2,-1.86,-6.02,19.2,0.3518,0.6379,0"
    missing = run(str(log), "val_ade_k1")
    assert missing.returncode != 0 and "no column val_ade_k1" in missing.stderr
