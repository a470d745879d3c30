#!/usr/bin/env bash
# The physics fidelity of every walker's own setting (`gac bench-sim --fidelity`): 200 random
# genomes at the project's step and solver iterations against the reference (1/960 s, 50
# iterations): rank correlation of fitness >= 0.95, joint limits within 2 degrees, no joint
# separation, no blow-up the reference lacks. Exit 1 if any walker fails (all are run).
# Usage: fidelity.sh [GAC] [GENOMES]
set -uo pipefail
gac="${1:-build/bin/gac}"
genomes="${2:-200}"
here="$(cd "$(dirname "$0")/.." && pwd)"
status=0
for sample in 3dof 5dof 7dof quadruped-8dof 11dof 15dof-humanoid; do
  "$gac" bench-sim "$here/samples/$sample" --fidelity --genomes "$genomes" --threads 2 || status=1
done
exit "$status"
