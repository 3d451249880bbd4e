# SPDX-License-Identifier: BSD-3-Clause
"""Shared helpers of the scikit-learn peer scripts: run doorgeom_bench with DOORGEOM_PEER_DIR set
(so it writes its inputs and labels), read its JSON timings, and time Python callables."""
import json
import os
import subprocess
import tempfile
import time


def run_bench(bench, benchmark_filter, min_time="0.5"):
    """Runs doorgeom_bench; returns (peer_dir, {benchmark name: real time in seconds})."""
    peer_dir = tempfile.mkdtemp(prefix="doorgeom_peer_")
    env = dict(os.environ, DOORGEOM_PEER_DIR=peer_dir)
    out = subprocess.run([bench, f"--benchmark_filter={benchmark_filter}", "--benchmark_format=json",
                          f"--benchmark_min_time={min_time}"],
                         check=True, capture_output=True, text=True, env=env).stdout
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    times = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") == "aggregate" or "BigO" in b["name"] or "RMS" in b["name"]:
            continue
        times[b["name"]] = b["real_time"] * scale[b["time_unit"]]
    return peer_dir, times


def best_time(fn, repeat=3, budget=20.0):
    """Best wall time of `repeat` calls (fewer when one call exceeds the budget); returns
    (seconds, last result)."""
    best, result, spent = float("inf"), None, 0.0
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = fn()
        dt = time.perf_counter() - t0
        best, spent = min(best, dt), spent + dt
        if spent > budget:
            break
    return best, result
