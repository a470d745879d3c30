#!/usr/bin/env python3
"""Our CMA-ES against pycma (PyPI `cma`, a reference check, never a dependency).

Evaluations until the best fitness is <= 1e-8 on sphere, ellipsoid and Rosenbrock in 10 and
40 dimensions, medians over 10 seeds, ours (`gac bench-ga --optimiser cmaes`) next to pycma's
on the same functions of the same genes (x = 10.24 g - 5.12, g in [0,1], sigma0 0.3 in gene
units, start mean uniform in the box, IPOP restarts with doubling population on both sides).
Skipped with a message (exit 0) when pycma cannot be imported; exit 1 when a median differs
from pycma's by more than --tolerance.

    python3 -m venv /tmp/cmaref && /tmp/cmaref/bin/pip install cma
    /tmp/cmaref/bin/python bench/cmaes_reference.py --gac build/bin/gac
"""

import argparse
import json
import math
import statistics
import subprocess
import sys
import warnings

TARGET = 1e-8
SIGMA0 = 0.3
MAX_RESTARTS = 9


def coordinate(gene):
    return 10.24 * gene - 5.12


def sphere(genes):
    return sum(coordinate(g) ** 2 for g in genes)


def ellipsoid(genes):
    n = len(genes)
    return sum(10.0 ** (6.0 * i / (n - 1) if n > 1 else 0.0) * coordinate(g) ** 2 for i, g in enumerate(genes))


def rosenbrock(genes):
    x = [coordinate(g) for g in genes]
    return sum(100.0 * (x[i + 1] - x[i] ** 2) ** 2 + (1.0 - x[i]) ** 2 for i in range(len(x) - 1))


FUNCTIONS = {"sphere": sphere, "ellipsoid": ellipsoid, "rosenbrock": rosenbrock}


def ours(gac, problem, dimension, seed):
    """Evaluations our CMA-ES needs to reach TARGET (None if it did not)."""
    output = subprocess.run(
        [gac, "bench-ga", "--optimiser", "cmaes", "--problem", problem, "--dim", str(dimension),
         "--seed", str(seed), "--good-solution", str(TARGET), "--generations", "1000000",
         "--sigma0", str(SIGMA0), "--max-restarts", str(MAX_RESTARTS), "--json"],
        check=True, capture_output=True, text=True).stdout
    result = json.loads(output)
    return result["evaluations"] if result["best_fitness"] <= TARGET else None


def reference(cma, numpy, problem, dimension, seed):
    """Evaluations pycma (default options, bounds [0,1], IPOP by hand) needs to reach TARGET."""
    function = FUNCTIONS[problem]
    rng = numpy.random.default_rng(seed)
    population = 4 + int(3 * math.log(dimension))
    evaluations = 0
    for restart in range(MAX_RESTARTS + 1):
        options = {"bounds": [0, 1], "popsize": population, "seed": seed * 1000 + restart + 1,
                   "verbose": -9, "ftarget": TARGET, "maxfevals": 10 ** 7}
        strategy = cma.CMAEvolutionStrategy(list(rng.uniform(0, 1, dimension)), SIGMA0, options)
        while not strategy.stop():
            samples = strategy.ask()
            values = [function(list(x)) for x in samples]
            strategy.tell(samples, values)
            evaluations += len(samples)
            if min(values) <= TARGET:
                return evaluations
        population *= 2
    return None


def median(values):
    reached = [v for v in values if v is not None]
    if len(reached) * 2 <= len(values):
        return None  # most runs failed: no meaningful median
    # Failed runs count as worse than any success.
    ordered = sorted(values, key=lambda v: math.inf if v is None else v)
    middle = ordered[len(ordered) // 2 - 1: len(ordered) // 2 + 1] if len(ordered) % 2 == 0 else [ordered[len(ordered) // 2]]
    if any(v is None for v in middle):
        return None
    return statistics.mean(middle)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--gac", default="build/bin/gac")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--tolerance", type=float, default=0.10, help="allowed relative difference of the medians")
    parser.add_argument("--problems", default="sphere,ellipsoid,rosenbrock")
    parser.add_argument("--dimensions", default="10,40")
    arguments = parser.parse_args()
    try:
        warnings.simplefilter("ignore")
        import cma
        import numpy
    except ImportError as error:
        print(f"cmaes_reference: skipped, pycma is not installed ({error}); "
              "python3 -m venv /tmp/cmaref && /tmp/cmaref/bin/pip install cma")
        return 0

    print(f"pycma {cma.__version__}; evaluations to f <= {TARGET:g}, medians over {arguments.seeds} seeds")
    print(f"{'problem':<11} {'n':>3} {'ours':>9} {'pycma':>9} {'ours/pycma':>10} {'ours ok':>7} {'pycma ok':>8}")
    within = True
    for problem in arguments.problems.split(","):
        for dimension in (int(d) for d in arguments.dimensions.split(",")):
            seeds = range(1, arguments.seeds + 1)
            our_runs = [ours(arguments.gac, problem, dimension, seed) for seed in seeds]
            reference_runs = [reference(cma, numpy, problem, dimension, seed) for seed in seeds]
            our_median, reference_median = median(our_runs), median(reference_runs)
            ratio = our_median / reference_median if our_median and reference_median else math.nan
            ok = not math.isnan(ratio) and abs(ratio - 1.0) <= arguments.tolerance
            within = within and ok
            print(f"{problem:<11} {dimension:>3} {our_median or math.nan:>9.0f} {reference_median or math.nan:>9.0f} "
                  f"{ratio:>10.3f} {sum(r is not None for r in our_runs):>4}/{len(our_runs):<2} "
                  f"{sum(r is not None for r in reference_runs):>5}/{len(reference_runs):<2}{'' if ok else '  <- outside'}",
                  flush=True)
    print("all medians within {:.0%} of pycma's".format(arguments.tolerance) if within else "some medians differ by more")
    return 0 if within else 1


if __name__ == "__main__":
    sys.exit(main())
