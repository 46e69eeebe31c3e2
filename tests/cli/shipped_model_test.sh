#!/usr/bin/env bash
# The shipped learned parker (models/guided_parker) loads with today's code
# (its observation layout is the env's) and parks from the aisle lane of an
# empty lot; a checkpoint whose weights were cut short is a one-line error.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
cd "$src"
out=$("$parkrl" eval --checkpoint models/guided_parker --scenario scenarios/bay_easy.yaml --episodes 3 --seed 1000 \
  --deterministic 2>&1)
code=$?
if [[ $code -ne 0 ]] || ! printf '%s\n' "$out" | grep -q 'success 100.00'; then
  echo "FAIL shipped model: exit $code: $out"; fail=1
fi
cp -r models/guided_parker "$tmp/cut"
truncate -s 1000 "$tmp/cut/checkpoint/model.safetensors"
err=$("$parkrl" eval --checkpoint "$tmp/cut" --scenario scenarios/bay_easy.yaml --episodes 1 2>&1 >/dev/null)
code=$?
if [[ $code -ne 2 || $(printf '%s\n' "$err" | wc -l) -ne 1 || "$err" != *model.safetensors* ]]; then
  echo "FAIL truncated: exit $code, '$err'"; fail=1
fi
exit $fail
