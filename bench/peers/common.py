# SPDX-License-Identifier: BSD-3-Clause
"""Shared helpers of the scikit-learn peer scripts: run doorgeom_bench with DOORGEOM_PEER_DIR set
(so it writes its inputs and labels), read its JSON timings, and time Python callables."""
import json
import os
import subprocess
import tempfile
import time


def run_bench(bench, benchmark_filter, min_time="0.5"):
    """Runs doorgeom_bench; returns (peer_dir, {benchmark name: CPU time in seconds}). CPU time,
    not wall time: the machine is shared, and best_time below measures Python's CPU time too."""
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
        times[b["name"]] = b["cpu_time"] * scale[b["time_unit"]]
    return peer_dir, times


def best_time(fn, repeat=3, budget=20.0):
    """Best CPU time (time.process_time: all threads of this process) of `repeat` calls (fewer
    when they exceed the budget); returns (seconds, last result)."""
    best, result, spent = float("inf"), None, 0.0
    for _ in range(repeat):
        t0 = time.process_time()
        result = fn()
        dt = time.process_time() - t0
        best, spent = min(best, dt), spent + dt
        if spent > budget:
            break
    return best, result
