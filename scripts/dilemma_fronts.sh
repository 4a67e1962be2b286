#!/usr/bin/env bash
# The paper's dilemma measured (issue 21, item 5): tuned fronts of steady rms
# error against steady sign flips per heading mode, on seed-pulse, confirmed on
# seed-obstacles and ellipse-convoy. Prints every front and writes the plot the
# README shows. Usage: scripts/dilemma_fronts.sh [EVALUATIONS] [PNG]
set -euo pipefail
cd "$(dirname "$0")/.."
evaluations="${1:-600}"
png="${2:-docs/figures/dilemma_fronts.png}"
cargo run --release --example dilemma_fronts -- --evaluations "$evaluations" --png "$png"
