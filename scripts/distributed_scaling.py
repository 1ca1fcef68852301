#!/usr/bin/python3
"""The scaling model of docs/DISTRIBUTED.md ("Past one machine"): the time of one training step
on W ranks from constants measured on the CI machine (`modescope bench train`, 2026-12-17).

  T_1(B) = a + b B                      one process, B windows per step
  T_W(B) = a + b_split B / W + dup(B) + bytes_W(B) / bandwidth + latency_W

a is the step's fixed cost (operator dispatch, the optimiser), paid by every rank; b_split the
per-window work the ranks share; dup the work every rank repeats (crowded steps: unpacking the
gathered factors; small steps: their coding rates, computed on every rank). Bytes per rank and
step: a ring all-reduce sends 2 (W - 1) / W of its buffer, an all-gather (W - 1) / W of the whole.
Every collective pays latency per ring step: 2 (W - 1) for an all-reduce, W - 1 for an all-gather.
It leaves out the wait for the slowest rank and the 2-core machine's contention (1.75x ceiling).

Usage: scripts/distributed_scaling.py [--bandwidth GBPS] [--latency MS]
"""
import argparse

# ETH/UCY (eth training windows, batch 8: every predicted step has 2d = 256 edges or more).
ETH = dict(a=4.0, b=4.53, b_split=4.53, dup_per_window=0.0, dup=2.8,
           sums_mb=1.19, factors_mb=1.58, rows_mb_per_window=0.0)
# TrajNet (small windows: every step under 2d edges, so the rows are gathered and the coding
# rates, 0.16 ms per window, are computed on every rank).
TRAJNET = dict(a=2.2, b=0.74, b_split=0.58, dup_per_window=0.16, dup=0.0,
               sums_mb=0.0, factors_mb=0.0, rows_mb_per_window=0.023)
PARAMS_MB = 0.55  # the gradients' all-reduce (the model's weights)


def step_ms(c, batch, w, bandwidth_gbps, latency_ms):
    if w == 1:
        return c["a"] + c["b"] * batch
    compute = c["a"] + c["b_split"] * batch / w + c["dup"] + c["dup_per_window"] * batch
    reduce_mb = PARAMS_MB + c["sums_mb"]
    gather_mb = c["factors_mb"] + c["rows_mb_per_window"] * batch
    sent_mb = 2 * (w - 1) / w * reduce_mb + (w - 1) / w * gather_mb
    collectives = [2 * (w - 1)] * (2 if c["sums_mb"] else 1) + [w - 1]  # all-reduces, then the all-gather
    comm = sent_mb / bandwidth_gbps + sum(collectives) * latency_ms  # MB / (GB/s) = ms
    return compute + comm, sent_mb


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bandwidth", type=float, default=0.58, help="GB/s per rank (0.58: loopback, measured)")
    ap.add_argument("--latency", type=float, default=0.1, help="ms per ring step of a collective")
    args = ap.parse_args()
    print(f"bandwidth {args.bandwidth} GB/s, latency {args.latency} ms per ring step")
    print("| data | batch | ranks | MB sent per rank and step | step ms | speed-up | efficiency |")
    print("|---|---|---|---|---|---|---|")
    for name, c in (("ETH/UCY", ETH), ("TrajNet", TRAJNET)):
        for batch, weak in ((8, False), (32, False), (None, True)):
            for w in (1, 2, 4, 8, 16, 64):
                b = 8 * w if weak else batch
                if w > b:
                    continue  # a rank needs a window
                t1 = step_ms(c, b, 1, args.bandwidth, args.latency)
                if w == 1:
                    continue
                tw, sent = step_ms(c, b, w, args.bandwidth, args.latency)
                label = f"8 per rank ({b})" if weak else str(b)
                print(f"| {name} | {label} | {w} | {sent:.2f} | {tw:.1f} | {t1 / tw:.2f} | {t1 / tw / w:.2f} |")


if __name__ == "__main__":
    main()
