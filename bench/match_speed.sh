#!/usr/bin/env bash
# Lock-step match speed: aibo-world and N aibo-robot processes for T seconds of virtual time,
# with Crawl (walks; no camera observer, so nothing is rendered) and BallTrack (observes the
# camera: every image is rendered and run through the CMOS model). Prints world ticks per
# second of wall time and the real-time factor (virtual seconds per wall second), boot
# included; the world steps nothing until all N have joined. Usage: bench/match_speed.sh [BUILD_DIR] [SECONDS] [N...]
set -euo pipefail
build=${1:-build}
seconds=${2:-10}
shift $(( $# > 2 ? 2 : $# )) || true
counts=("$@")
[ ${#counts[@]} -eq 0 ] && counts=(1 2 4 8)
ticks=$(awk -v s="$seconds" 'BEGIN { printf "%d", s / 0.008 + 0.5 }')
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

run() {  # sample count -> "wall_s"
    local sample=$1 count=$2
    rm -f "$scratch/world.err"
    timeout 600 "$build/bin/aibo-world" --port 0 --ticks "$ticks" --wait-for "$count" \
        >"$scratch/world.out" 2>"$scratch/world.err" &
    local world=$!
    local port=""
    for _ in $(seq 200); do
        port=$(sed -n 's/.*listening on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$scratch/world.err" 2>/dev/null || true)
        [ -n "$port" ] && break
        sleep 0.02
    done
    local start end
    start=$(date +%s.%N)
    local pids=()
    for i in $(seq "$count"); do
        local team=red
        (( i % 2 == 0 )) && team=blue
        "$build/bin/aibo-robot" "$build/sample_robots/$sample/MS" --world "127.0.0.1:$port" \
            --name "$sample$i" --team "$team" >/dev/null 2>"$scratch/robot$i.err" &
        pids+=($!)
    done
    wait "$world"
    end=$(date +%s.%N)
    for pid in "${pids[@]}"; do wait "$pid" || true; done
    if ! grep -q "$ticks ticks done" "$scratch/world.err"; then
        echo "match_speed: the world did not finish $ticks ticks:" >&2
        cat "$scratch/world.err" >&2
        exit 1
    fi
    awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}

printf "%-10s %7s %10s %12s %12s\n" sample robots wall_s ticks_per_s realtime_x
for sample in Crawl BallTrack; do
    for count in "${counts[@]}"; do
        wall=$(run "$sample" "$count")
        awk -v s="$sample" -v n="$count" -v w="$wall" -v t="$ticks" -v v="$seconds" \
            'BEGIN { printf "%-10s %7d %10.2f %12.0f %12.1f\n", s, n, w, t / w, v / w }'
    done
done
