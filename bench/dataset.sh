#!/usr/bin/env bash
# Throughput of `geardyn dataset` (bench/dataset.md): 1 s records at 20 kHz on 2 cores, with the
# thread time per stage (integration, sensor, analysis, writing) that the command prints. Each
# spec runs into a fresh folder under bench/out/; the summary lines go to bench/out/dataset.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p geardyn-cli
mkdir -p bench/out
: > bench/out/dataset.txt
for spec in bench/dataset-1s.toml bench/dataset-1s-loose.toml bench/dataset-1s-independent.toml \
            bench/dataset-1s-accelerometer.toml; do
  out="bench/out/$(basename "$spec" .toml)"
  rm -rf "$out"
  target/release/geardyn dataset "$spec" --out "$out" --jobs 2 | tee -a bench/out/dataset.txt
done
