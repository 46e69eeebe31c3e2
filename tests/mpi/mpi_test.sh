#!/usr/bin/env bash
# Runs mpi_check (and parkrl train) under mpirun -np 2 on loopback.
set -u
check=$1
parkrl=$2
src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
if ! "${mpi[@]}" "$check" "$src" "$tmp"; then echo "FAIL: mpi_check"; exit 1; fi
# The command line: 2 ranks train, rank 0 writes one set of logs; a bad run
# folder is one error line and status 2.
out=$("${mpi[@]}" "$parkrl" train --config "$src/scenarios/runs/rarlap_ppo.yaml" --steps 4096 --envs 4 --threads 1 --out "$tmp/cli" 2>&1)
if [[ $? -ne 0 || ! -s $tmp/cli/checkpoint/rank_1.safetensors || $(grep -c "^train: done" <<<"$out") -ne 1 ]]; then
  echo "FAIL: parkrl train under mpirun: $out"; exit 1
fi
err=$("${mpi[@]}" "$parkrl" train --config "$src/scenarios/runs/rarlap_ppo.yaml" --steps 4096 --out "$tmp/cli" 2>&1 >/dev/null)
code=$?
if [[ $code -ne 2 || $(grep -c "already exists" <<<"$err") -ne 1 ]]; then echo "FAIL: existing folder: exit $code, '$err'"; exit 1; fi
# A 2-rank checkpoint resumed by one process: refused, one line, status 2.
err=$("$parkrl" train --resume --out "$tmp/cli" 2>&1 >/dev/null)
code=$?
if [[ $code -ne 2 || "$err" != *"written by 2 rank(s); resume it with as many (started with 1)" || $(wc -l <<<"$err") -ne 1 ]]; then
  echo "FAIL: resume with another rank count: exit $code, '$err'"; exit 1
fi
echo "ok"
