#!/usr/bin/env bash
# The tiers table: the scripted driver, the Hybrid A* planner, the guide (the
# guided observation's route and tracker: the expert the learned parker
# imitates) and (given --checkpoint RUN) a trained policy on every
# difficulty tier and the held-out lots (sumo_heldout/), on the same
# held-out scenarios (drive and eval --seed draw the same ones), with the
# strict parked criterion; plus the share of each tier's scenarios that the
# planner oracle (no margin, full lock, 100,000 expansions) finds no path for.
#   tools/benchmark_tiers.sh [--episodes 100] [--seed 1000] [--checkpoint runs/default/train] [--out runs/tiers]
#                            [--jobs 1] [--tiers "bay parallel_normal"]
# --jobs N runs N tiers at once (the figures are the same; the policy's wall
# time per episode is then measured under that load).
# Writes OUT/table.md (and OUT/<tier>/<controller>/ with every episode).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
episodes=100 seed=1000 checkpoint="" out="$root/runs/tiers" feasibility=100 max_steps=600 jobs=1 only=""
while (($#)); do
  case $1 in
    --episodes) episodes=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --checkpoint) checkpoint=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --feasibility) feasibility=$2; shift 2 ;;  # scenarios per tier for the oracle (0: skip)
    --max-steps) max_steps=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --tiers) only=$2; shift 2 ;;
    *) echo "benchmark_tiers: unknown option $1" >&2; exit 2 ;;
  esac
done
"$root/tools/build.sh" >/dev/null
. "$root/tools/setup.sh"
parkrl="${PARKRL_BUILD_DIR:-$root/build}/src/cli/parkrl"
tiers=(bay_easy bay bay_normal bay_complex angled parallel_normal parallel_complex parallel_extreme rarlap bay_sumo heldout_street heldout_curb)
if [[ -n $only ]]; then read -ra tiers <<<"$only"; fi
cd "$root"
mkdir -p "$out"
run_tier() {
  local t=$1 c start
  echo "tiers: $t" >&2
  mkdir -p "$out/$t"
  for c in scripted planner guide; do
    "$parkrl" drive --controller "$c" --scenario "scenarios/$t.yaml" --episodes "$episodes" --seed "$seed" \
      --max-steps "$max_steps" --out "$out/$t/$c" --overwrite >"$out/$t/$c.log"
  done
  if [[ -n $checkpoint ]]; then
    start=$(date +%s.%N)
    "$parkrl" eval --checkpoint "$checkpoint" --scenario "scenarios/$t.yaml" --episodes "$episodes" --seed "$seed" \
      --deterministic --out "$out/$t/policy" --images 0 --overwrite >"$out/$t/policy.log" 2>&1 || echo "tiers: eval on $t failed (see $out/$t/policy.log)" >&2
    echo "$(date +%s.%N) $start $episodes" | awk '{printf "{\"wall_ms_per_episode\": %.3f}\n", 1000 * ($1 - $2) / $3}' >"$out/$t/policy_time.json"
  fi
  if ((feasibility > 0)); then
    "$parkrl" plan --scenario "scenarios/$t.yaml" --seed 500000 --count "$feasibility" --oracle >"$out/$t/oracle.log"
  fi
}
running=0
for t in "${tiers[@]}"; do
  if ((running >= jobs)); then wait -n; running=$((running - 1)); fi
  run_tier "$t" &
  running=$((running + 1))
done
wait
python3 - "$out" "$episodes" "$seed" "$checkpoint" "$max_steps" "${tiers[@]}" <<'PY'
import json, os, sys
out, episodes, seed, checkpoint, max_steps, tiers = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6:]
def pct(e):
    v, (lo, hi) = e["value"], e["ci95"]
    return "%.0f (%.0f-%.0f)" % (100 * v, 100 * lo, 100 * hi)
def num(e, f="%.1f"):
    return "-" if e["value"] is None else f % e["value"]
rows = ["| tier | controller | success % (95 % CI) | collision % | timeout % | path m | gear changes | steps | compute per episode |",
        "|---|---|---|---|---|---|---|---|---|"]
feas = ["| tier | scenarios | oracle finds no path | share |", "|---|---|---|---|"]
park = ["| tier | both parked | planner steps | policy steps | policy - planner (95 % CI, paired) |", "|---|---|---|---|---|"]
for t in tiers:
    for c in ("scripted", "planner", "guide", "policy"):
        f = os.path.join(out, t, c, "metrics.json")
        if not os.path.exists(f):
            continue
        m = json.load(open(f))
        e = m["estimates"]
        compute = "-"
        if c in ("planner", "guide"):
            compute = "%.1f ms planning" % json.load(open(os.path.join(out, t, c, "planner.json")))["planning_time_ms_per_episode"]
        if c == "policy" and os.path.exists(os.path.join(out, t, "policy_time.json")):
            compute = "%.1f ms (eval wall)" % json.load(open(os.path.join(out, t, "policy_time.json")))["wall_ms_per_episode"]
        rows.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (t, c, pct(e["success_rate"]), pct(e["collision_rate"]),
                    pct(e["timeout_rate"]), num(e["path_length_m"]), num(e["gear_changes"]), num(e["steps_per_episode"], "%.0f"), compute))
    # Time to park, paired: the episodes (the same scenarios) that both the
    # planner and the policy parked, so that timeouts and failures do not count.
    fp, fq = (os.path.join(out, t, c, "metrics.json") for c in ("planner", "policy"))
    if os.path.exists(fp) and os.path.exists(fq):
        p, q = (json.load(open(x))["per_episode"] for x in (fp, fq))
        both = [i for i in range(min(len(p["outcome"]), len(q["outcome"])))
                if p["outcome"][i] == "success" and q["outcome"][i] == "success"]
        if both:
            d = [q["steps"][i] - p["steps"][i] for i in both]
            mean = sum(d) / len(d)
            sd = (sum((x - mean) ** 2 for x in d) / max(1, len(d) - 1)) ** 0.5
            half = 1.96 * sd / len(d) ** 0.5
            park.append("| %s | %d | %.0f | %.0f | %+.1f (%+.1f to %+.1f) |" % (
                t, len(both), sum(p["steps"][i] for i in both) / len(both), sum(q["steps"][i] for i in both) / len(both),
                mean, mean - half, mean + half))
    log = os.path.join(out, t, "oracle.log")
    if os.path.exists(log):
        lines = [l for l in open(log) if l.startswith("seed ")]
        none = sum(" no path " in l for l in lines)
        feas.append("| %s | %d | %d | %.1f %% |" % (t, len(lines), none, 100.0 * none / max(1, len(lines))))
with open(os.path.join(out, "table.md"), "w") as f:
    f.write("# Tiers: scripted driver, planner, guide%s\n\n" % (", policy" if checkpoint else ""))
    f.write("`tools/benchmark_tiers.sh --episodes %s --seed %s%s`: %s held-out episodes per tier and controller (the same\n"
            "scenarios for each), the strict criterion (95 %% of the footprint in the slot, within 5 deg, stopped), the ODE car;\n"
            "built-in controllers get %s decisions (%.0f s), the policy its training episode limit.\n\n"
            % (episodes, seed, (" --checkpoint " + checkpoint) if checkpoint else "", episodes, max_steps, 0.1 * int(max_steps)))
    f.write("\n".join(rows) + "\n\n")
    if len(park) > 2:
        f.write("## Time to park\n\n"
                "Decisions (0.1 s each) to park, over the episodes that the planner and the policy both parked (the same scenarios);\n"
                "the interval is the normal one of the paired differences.\n\n")
        f.write("\n".join(park) + "\n\n")
    if len(feas) > 2:
        f.write("## Feasibility: scenarios without any collision-free path\n\n"
                "The planner as oracle (no clearance margin, the full steering range, at most 100,000 expansions) on other seeds of each tier; a spec\n"
                "with `feasibility: {require_path: true}` rejects these when generating.\n\n")
        f.write("\n".join(feas) + "\n")
print(open(os.path.join(out, "table.md")).read())
PY
