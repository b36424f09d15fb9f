#!/usr/bin/env python3
"""SPH throughput, threads, ranks, cost against N and memory of pair sph/quintic/viscous.

    /usr/bin/python3 examples/benchmarks/sph_throughput/run_bench.py [--lmp build/lmp]
        [--out DIR] [--repeat 3] [--quick]

Every number is the median of --repeat runs, measured side by side in this one run on this
machine. Writes sph_throughput.csv (one row per case) into --out (default: this folder).

  cost       full and morris at 128^2 particles, 1 rank, 1 thread: particle-steps/s and pair
             interactions/s (half-list neighbour pairs x neighbour passes x steps / loop time;
             passes: full 2 (strain rate, force), morris 1)
  omp        the /omp variant (-sf omp) at 256^2 with 1 and 2 threads, and the plain style
  mpi        256^2 on 1 and 2 MPI ranks
  size       full at N^2 = 1e4 ... 1e6 particles: seconds per particle-step
  memory     LAMMPS's per-rank memory at each size: bytes per particle (slope)
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
DECK = os.path.join(HERE, "in.sph_throughput")
PASSES = {"full": 2, "morris": 1}


def parse_log(path):
    text = open(path).read()
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                  text)
    if not m:
        raise RuntimeError(f"no loop time in {path}")
    out = {"loop_s": float(m.group(1)), "procs": int(m.group(2)), "steps": int(m.group(3)),
           "atoms": int(m.group(4))}
    m = re.search(r"Total # of neighbors = (\d+)", text)
    out["neighbors"] = int(m.group(1)) if m else 0
    m = re.search(r"Neighbor list builds = (\d+)", text)
    out["builds"] = int(m.group(1)) if m else -1
    mm = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = ([0-9.]+) \| ([0-9.]+) \| "
                    r"([0-9.]+) Mbytes", text)
    out["mem_mb_per_rank"] = float(mm[-1][2]) if mm else float("nan")
    return out


def run(lmp, N, visc, nsteps, ranks=1, threads=1, omp=False, repeat=3, work=".", style="sphdem"):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    res = []
    for r in range(repeat):
        log = os.path.join(work, f"log.N{N}.{visc}.{style}.np{ranks}.t{threads}."
                                 f"{'omp' if omp else 'plain'}.{r}")
        cmd = [lmp]
        if omp:
            cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
        cmd += ["-in", DECK, "-var", "N", str(N), "-var", "visc", visc, "-var", "nsteps",
                str(nsteps), "-var", "style", style, "-log", log, "-screen", "none"]
        if ranks > 1:
            # build/lmp sets LAMMPS_PLUGIN_PATH itself on every rank
            cmd = ["mpirun", "-np", str(ranks), "--bind-to", "core", "-x", "OMP_NUM_THREADS"] + cmd
        subprocess.run(cmd, check=True, env=env, cwd=work)
        res.append(parse_log(log))
    best = dict(res[0])
    best["loop_s"] = statistics.median(r["loop_s"] for r in res)
    best["loop_s_all"] = " ".join(f"{r['loop_s']:.4g}" for r in res)
    best["particle_steps_per_s"] = best["atoms"] * best["steps"] / best["loop_s"]
    best["pair_interactions_per_s"] = (best["neighbors"] * PASSES[visc] * best["steps"]
                                       / best["loop_s"])
    best.update(N=N, visc=visc, ranks=ranks, threads=threads, repeats=repeat,
                style=("omp" if omp else "plain") if style == "sphdem" else style,
                passes=PASSES[visc] if style == "sphdem" else 0)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="small sizes, 1 repeat: a smoke test")
    ap.add_argument("--check", action="store_true",
                    help="assert what does not depend on the machine: the half-list neighbour "
                         "count of the lattice (18 per atom) and that every case ran")
    a = ap.parse_args()
    lmp = os.path.abspath(a.lmp)
    os.makedirs(a.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="sph_throughput.", dir=a.out if a.quick else None)
    rep = 1 if a.quick else a.repeat
    Nc, Np = (32, 48) if a.quick else (128, 256)
    sizes = [32, 48] if a.quick else [100, 178, 316, 562, 1000]
    psteps = 2e5 if a.quick else 2e7    # particle-steps per size point

    rows = []

    def add(case, r):
        r["case"] = case
        rows.append(r)
        print(f"{case:7s} N={r['N']:5d} {r['visc']:6s} {r['style']:5s} np={r['ranks']} "
              f"t={r['threads']}: {r['particle_steps_per_s']:.4g} p-steps/s, "
              f"{r['pair_interactions_per_s']:.4g} pair-int/s, "
              f"{r['neighbors'] / r['atoms']:.2f} neigh/atom, loop {r['loop_s_all']} s",
              flush=True)

    for visc in ("full", "morris"):
        add("cost", run(lmp, Nc, visc, 200 if not a.quick else 20, repeat=rep, work=work))
    nst = 100 if not a.quick else 20
    add("omp", run(lmp, Np, "full", nst, repeat=rep, work=work))
    for t in (1, 2):
        add("omp", run(lmp, Np, "full", nst, threads=t, omp=True, repeat=rep, work=work))
    for np_ in (1, 2):
        add("mpi", run(lmp, Np, "full", nst, ranks=np_, repeat=rep, work=work))
    for N in sizes:
        nsteps = max(10, int(round(psteps / (N * N))))
        add("size", run(lmp, N, "full", nsteps, repeat=rep, work=work))
    # memory: the same lattice and neighbour lists with LAMMPS's pair zero + fix nve, at the
    # two largest sizes; SPHDEM's own per-atom memory is the difference of the slopes
    for N in sizes[-2:]:
        add("memzero", run(lmp, N, "full", 10, repeat=1, work=work, style="zero"))

    keys = ["case", "N", "atoms", "visc", "style", "ranks", "threads", "steps", "repeats",
            "loop_s", "loop_s_all", "particle_steps_per_s", "neighbors", "passes",
            "pair_interactions_per_s", "builds", "mem_mb_per_rank"]
    out = os.path.join(a.out, "sph_throughput.csv")
    with open(out, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)

    # summary: speed-ups and memory slope
    def rate(case, **kw):
        for r in rows:
            if r["case"] == case and all(r[k] == v for k, v in kw.items()):
                return r["particle_steps_per_s"]
        return float("nan")
    s_omp = rate("omp", style="omp", threads=2) / rate("omp", style="omp", threads=1)
    s_omp_plain = rate("omp", style="omp", threads=2) / rate("omp", style="plain")
    s_mpi = rate("mpi", ranks=2) / rate("mpi", ranks=1)
    sz = [r for r in rows if r["case"] == "size"]
    cost = [r["loop_s"] / (r["atoms"] * r["steps"]) for r in sz]
    big, small = sz[-1], sz[-2]
    slope = ((big["mem_mb_per_rank"] - small["mem_mb_per_rank"]) * 1048576.0
             / (big["atoms"] - small["atoms"]))
    print(f"OpenMP 2 threads / 1 thread (omp style): {s_omp:.3f}; / plain style: {s_omp_plain:.3f}")
    print(f"MPI 2 ranks / 1 rank: {s_mpi:.3f}")
    print("seconds per particle-step against N: "
          + ", ".join(f"{r['atoms']}: {c:.4g}" for r, c in zip(sz, cost))
          + f"; max/min {max(cost) / min(cost):.3f}")
    mz = [r for r in rows if r["case"] == "memzero"]
    slope0 = ((mz[-1]["mem_mb_per_rank"] - mz[-2]["mem_mb_per_rank"]) * 1048576.0
              / (mz[-1]["atoms"] - mz[-2]["atoms"]))
    print(f"memory per particle, slope {small['atoms']}->{big['atoms']}: LAMMPS total "
          f"{slope:.0f} bytes, without SPHDEM (pair zero, fix nve) {slope0:.0f}, SPHDEM's own "
          f"{slope - slope0:.0f}")
    print(f"wrote {out}")
    if a.check:
        # the square lattice has 36 points within the neighbour cutoff 3.3 dx (3h + skin):
        # 18 per atom in the half list, exactly while the list is the initial one; after a
        # rebuild on the deformed lattice (the vortex moves particles), within 3 %
        def ok(r):
            if r["builds"] == 0:
                return r["neighbors"] == 18 * r["atoms"]
            return abs(r["neighbors"] / (18.0 * r["atoms"]) - 1.0) < 0.03
        bad = [r for r in rows if not ok(r)]
        for r in bad:
            print(f"CHECK FAILED: {r['case']} N={r['N']}: {r['neighbors']} neighbours after "
                  f"{r['builds']} rebuilds, expected 18 per atom")
        if bad or len(rows) != 7 + len(sizes) + 2:
            return 1
        print("check: every case ran; 18 half-list neighbours per atom in every run")
    return 0


if __name__ == "__main__":
    sys.exit(main())
