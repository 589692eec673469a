#!/usr/bin/env bash
# Instructions per notify-to-ready round trip, counted by callgrind (repeatable
# on a busy machine, unlike seconds): the bench tree runs for 1 and for 2
# virtual seconds, and the difference is divided by the extra round trips, so
# boot and shutdown cancel out.
set -euo pipefail
build=${1:-build}
tree=$build/bench/roundtrip/MS
[[ -d $tree ]] || { echo "run ./aibo build first ($tree is missing)" >&2; exit 1; }
count() {
    local out
    out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null \
        "$build/bin/aibo-robot" "$tree" --duration "$1" 2>&1)
    local ir trips
    ir=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' <<<"$out")
    trips=$(sed -n 's/RtSubject: \([0-9]*\) round trips/\1/p' <<<"$out")
    echo "$ir $trips"
}
read -r ir1 trips1 < <(count 1)
read -r ir2 trips2 < <(count 2)
echo "round trips: $trips1 in 1 s, $trips2 in 2 s (virtual)"
echo "instructions per round trip: $(( (ir2 - ir1) / (trips2 - trips1) ))"
