#!/usr/bin/env bash
# Builds the benchmarks in Release and reproduces the figures of bench/RESULTS.md:
#   out/bench/broad_phase.json   bench/broad_phase_bench ("Broad phase")
#   out/bench/rig_step.json      bench/rig_step_bench ("Full rig step time")
#   out/bench/machine.txt        nproc, CPU model, load average before and after each program
#
# Usage (from anywhere): bench/run_benchmarks.sh
# Environment:
#   BUILD_DIR   build folder (default build-bench, relative to the repository root)
#   BENCH_CPU   CPU to pin the programs to with taskset (default 1; empty = no pinning)
#   RIG_REPS    repetitions of rig_step_bench (default 5); BROAD_REPS of broad_phase_bench (3)
#   JOBS        parallel build jobs (default 2)
# Medians are the "_median" aggregates in the JSON files (or in the console output).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${root}"
build_dir="${BUILD_DIR:-build-bench}"
cpu="${BENCH_CPU-1}"
rig_reps="${RIG_REPS:-5}"
broad_reps="${BROAD_REPS:-3}"
jobs="${JOBS:-2}"
out_dir="${root}/out/bench"
mkdir -p "${out_dir}"

cmake -S . -B "${build_dir}" -DCMAKE_BUILD_TYPE=Release -DRIG_BUILD_GUI=OFF
cmake --build "${build_dir}" -j"${jobs}" --target broad_phase_bench rig_step_bench

pin=()
if [[ -n "${cpu}" ]] && command -v taskset >/dev/null; then pin=(taskset -c "${cpu}"); fi

machine="${out_dir}/machine.txt"
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "nproc: $(nproc)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
  echo "pinning: ${pin[*]:-none}"
} > "${machine}"

echo "before broad_phase_bench: $(uptime)" >> "${machine}"
"${pin[@]}" "${build_dir}/bench/broad_phase_bench" \
  --benchmark_repetitions="${broad_reps}" --benchmark_report_aggregates_only=true \
  --benchmark_out="${out_dir}/broad_phase.json" --benchmark_out_format=json
echo "after broad_phase_bench: $(uptime)" >> "${machine}"

echo "before rig_step_bench: $(uptime)" >> "${machine}"
"${pin[@]}" "${build_dir}/bench/rig_step_bench" \
  --benchmark_repetitions="${rig_reps}" --benchmark_enable_random_interleaving=true \
  --benchmark_out="${out_dir}/rig_step.json" --benchmark_out_format=json
echo "after rig_step_bench: $(uptime)" >> "${machine}"

cat "${machine}"
echo "JSON written to ${out_dir}/broad_phase.json and ${out_dir}/rig_step.json"
