"""Throughput of symbolize_frame on 1 and 2 local dask workers, against Symbolizer.pipe in one process.

    python benchmarks/scaling.py [--n 10000] [--partition 1000] [--runs 3]

Every rate is measured in this run on the same texts (the Lang2Sym guidance, cycled to --n), so the ratios to
single-process ``Symbolizer.pipe`` are what counts. Dask workers are processes with one thread each, started
and warmed up (spaCy imported, Symbolizer built) before timing. The measurements take turns, one of each per
round, and a rate is the best of --runs rounds, so that other load on the machine hits them all alike. Each
round also measures the machine's parallel capacity (what two busy processes get done against one), the
ceiling of any 2-worker speed-up at that moment. Needs the dask extra.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from contextlib import ExitStack
from importlib import metadata

import pandas as pd
from machine import machine
from symbolize import guidance_texts


def versions() -> str:
    return ", ".join(f"{p} {metadata.version(p)}" for p in ("spacy", "pandas", "dask", "distributed"))


def dask_run(
    stack: ExitStack, df: pd.DataFrame, workers: int, partition: int
) -> tuple[Callable[[], int], float]:
    """Start a local cluster of ``workers`` processes. Returns a function that symbolizes ``df`` on it, and
    what one task costs there in ms (the mean of 1000 tasks that do nothing)."""
    import dask.dataframe as dd
    from distributed import Client, LocalCluster

    from lang2sym.frame import cached_symbolizer, symbolize_frame, symbolize_meta

    cluster = stack.enter_context(
        LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    )
    client = stack.enter_context(Client(cluster, set_as_default=False))
    # Not persisted: persisted partitions stay where they landed (4 on one worker, 2 on the other, say) and
    # the tasks follow them; sent with the graph, the partitions go wherever a worker is free.
    ddf = dd.from_pandas(df, chunksize=partition)
    meta = symbolize_meta(ddf)
    addresses = list(client.scheduler_info()["workers"])
    assert len(addresses) == workers
    # each worker builds its Symbolizer in the thread that runs its tasks
    client.gather([client.submit(cached_symbolizer, workers=[a], pure=False) for a in addresses])
    keep = len(client.run_on_scheduler(_scheduler_tasks))

    def run() -> int:
        count = len(client.compute(ddf.map_partitions(symbolize_frame, meta=meta)).result())
        # The scheduler drops a result only after it is fetched; wait for that, or the next round (same
        # task keys) would be handed this round's results.
        deadline = time.monotonic() + 30
        while len(client.run_on_scheduler(_scheduler_tasks)) > keep:
            if time.monotonic() > deadline:
                raise RuntimeError("the scheduler still holds this round's results after 30 s")
            time.sleep(0.02)
        return count

    start = time.perf_counter()
    client.gather(client.map(_nothing, range(1000), pure=False))
    return run, time.perf_counter() - start  # seconds for 1000 tasks = ms per task


def _nothing(k: int) -> int:
    return k


def _spin(n: int = 5_000_000) -> float:
    """Seconds of a pure-Python loop: the unit of the machine's parallel capacity."""
    start = time.perf_counter()
    total = 0
    for i in range(n):
        total += i
    return time.perf_counter() - start


def parallel_capacity(pool: ProcessPoolExecutor) -> float:
    """How much more pure-Python work two busy processes get done than one, right now (2.0 on two idle
    cores; less when other jobs hold them). The ceiling for any 2-process speed-up measured beside it."""
    before = pool.submit(_spin).result()
    start = time.perf_counter()
    list(pool.map(_spin, [5_000_000, 5_000_000]))
    both = time.perf_counter() - start
    after = pool.submit(_spin).result()
    return (before + after) / both  # 2 x (mean time alone) / (time of the two at once)


def _scheduler_tasks(dask_scheduler) -> list[str]:
    return [str(key) for key in dask_scheduler.tasks]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000)
    parser.add_argument("--partition", type=int, default=1000, help="texts per dask partition")
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()

    from lang2sym import Symbolizer
    from lang2sym.frame import symbolize_frame

    load = os.getloadavg()  # other work on the machine skews every rate; reported with the figures
    texts = guidance_texts(args.n)
    df = pd.DataFrame({"text": texts})
    symbolizer = Symbolizer()
    list(symbolizer.pipe(texts[:200]))  # warm up
    with ExitStack() as stack:
        on_one, _ = dask_run(stack, df, 1, args.partition)
        on_two, overhead = dask_run(stack, df, 2, args.partition)
        runs: dict[str, Callable[[], int]] = {
            "Symbolizer.pipe, one process (baseline)": lambda: sum(1 for _ in symbolizer.pipe(texts)),
            "symbolize_frame, one process": lambda: len(symbolize_frame(df, symbolizer=symbolizer)),
            "Symbolizer.pipe, n_process=2": lambda: sum(1 for _ in symbolizer.pipe(texts, n_process=2)),
            "dask map_partitions, 1 local worker": on_one,
            "dask map_partitions, 2 local workers": on_two,
        }
        best = dict.fromkeys(runs, 0.0)
        pool = stack.enter_context(ProcessPoolExecutor(2))
        capacity = []
        for _ in range(args.runs):
            capacity.append(parallel_capacity(pool))
            for name, run in runs.items():
                start = time.perf_counter()
                count = run()
                best[name] = max(best[name], count / (time.perf_counter() - start))

    print(f"machine: {machine()}; {versions()}")
    print(
        f"texts: {len(texts)} (Lang2Sym guidance, mean {sum(map(len, texts)) / len(texts):.0f} chars), "
        f"dask partitions of {args.partition}, best of {args.runs} rounds"
    )
    base = best["Symbolizer.pipe, one process (baseline)"]
    for name, rate in best.items():
        print(f"{name:<44} {rate:8.0f} texts/s   {rate / base:5.2f} x baseline")
    two = best["dask map_partitions, 2 local workers"] / best["dask map_partitions, 1 local worker"]
    print(f"2 dask workers / 1 dask worker: {two:.2f}")
    shares = ", ".join(f"{c:.2f}" for c in capacity)
    print(f"parallel capacity, 2 busy processes / 1, each round: {shares} (2.00 on an idle 2-core machine)")
    print(f"dask cost of one task (1000 no-op tasks on the 2-worker cluster): {overhead:.2f} ms")
    print(f"load average (1 min) at the start and at the end: {load[0]:.2f}, {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
