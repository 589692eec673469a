#!/usr/bin/env bash
# The network's speed. (1) TCP echo round trips per second from a host client to the
# NetEcho sample on aibo-robot: 64-byte messages, one at a time, for 3 s of wall time, with
# the robot free-running and with --realtime. (2) UDP datagrams per second between robots in
# a lock-step match: two RadioFlood robots of one team (bench/robots/RadioFlood) broadcast
# 100-byte datagrams as fast as their stacks take them for 10 s of virtual time; the world's
# count of datagrams delivered, per second of wall time and of virtual time, with the
# bandwidth cap lifted and at the default 750 kbit/s. (3) TCP between two robots of a
# lock-step match (bench/robots/TcpStream): one streams 4 KiB blocks to the other over the
# world's radio for 10 s of virtual time; bytes received per second of virtual and of wall
# time, at the default link (750 kbit/s, 1 % loss) and with the cap lifted.
# Usage: bench/net_speed.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
scratch=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$scratch"' EXIT

echo_rate() {  # extra aibo-robot options -> round trips per second
    local offset=$(( 30000 + RANDOM % 20000 ))
    "$build/bin/aibo-robot" "$build/sample_robots/NetEcho/MS" --net-port-offset "$offset" "$@" \
        >"$scratch/echo.out" 2>"$scratch/echo.err" &
    local robot=$!
    local port=""
    for _ in $(seq 300); do
        port=$(sed -n 's/.*net: tcp 7007 -> 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$scratch/echo.err")
        [ -n "$port" ] && break
        sleep 0.02
    done
    python3 - "$port" <<'PY'
import socket, sys, time
s = socket.create_connection(("127.0.0.1", int(sys.argv[1])))
s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
msg = b"x" * 64
n = 0
end = time.monotonic() + 3.0
start = time.monotonic()
while time.monotonic() < end:
    s.sendall(msg)
    got = 0
    while got < len(msg):
        got += len(s.recv(len(msg) - got))
    n += 1
print("%.0f" % (n / (time.monotonic() - start)))
PY
    kill -INT "$robot"
    wait "$robot" 2>/dev/null || true
}

# A 10 s lock-step match of two robots of one team running ROBOT, NAME1 and NAME2, at the
# bandwidth given (kbit/s): TAG ROBOT NAME BANDWIDTH; its table in $scratch/TAG.txt, its
# logs in $scratch/TAG/.
pair_match() {
    printf 'radio_bandwidth_kbps = %s\n' "$4" >"$scratch/$1.world"
    cat >"$scratch/$1.match" <<M
world seed=1 realtime=no duration=10 port=0 field=$scratch/$1.world
robot name=${3}1 team=red ms=$build/bench/$2/MS start=-1000,0,0 net_port_offset=$(( 20000 + RANDOM % 10000 ))
robot name=${3}2 team=red ms=$build/bench/$2/MS start=1000,0,180 net_port_offset=$(( 31000 + RANDOM % 10000 ))
M
    "$build/bin/aibo-match" "$scratch/$1.match" --out "$scratch/$1" >"$scratch/$1.txt"
}

flood() {  # bandwidth_kbps -> "delivered wall_s virtual_s"
    local start end
    start=$(date +%s.%N)
    pair_match flood RadioFlood f "$1"
    end=$(date +%s.%N)
    local delivered
    delivered=$(sed -n 's/.*radio sent [0-9]* received \([0-9]*\) lost.*/\1/p' "$scratch/flood.txt" |
        awk '{ s += $1 } END { print s + 0 }')
    awk -v d="$delivered" -v a="$start" -v b="$end" \
        'BEGIN { printf "%d datagrams delivered in %.2f s wall, 10 s virtual: %.0f per wall s, %.0f per virtual s\n", d, b - a, d / (b - a), d / 10 }'
}

stream() {  # bandwidth_kbps -> "bytes, per virtual s, per wall s"
    local start end
    start=$(date +%s.%N)
    pair_match stream TcpStream s "$1"
    end=$(date +%s.%N)
    # The receiver's last line: "TcpStream: received N bytes at T s".
    sed -n 's/^TcpStream: received \([0-9]*\) bytes at \([0-9.]*\) s$/\1 \2/p' "$scratch/stream/s2.log" |
        tail -1 | awk -v a="$start" -v b="$end" \
        '{ printf "%d bytes in %.2f s virtual, %.2f s wall: %.0f kB per virtual s (%.0f kbit/s), %.0f kB per wall s\n", $1, $2, b - a, $1 / $2 / 1000, $1 * 8 / $2 / 1000, $1 / (b - a) / 1000 }'
}

echo "TCP echo, 64 bytes, host client <-> NetEcho on aibo-robot:"
echo "  free-running: $(echo_rate) round trips/s"
echo "  --realtime:   $(echo_rate --realtime) round trips/s"
echo "UDP broadcast between two robots in a lock-step match (100-byte datagrams):"
echo "  no bandwidth cap: $(flood 1000000)"
echo "  750 kbit/s cap:   $(flood 750)"
echo "TCP between two robots in a lock-step match, over the radio (4 KiB blocks):"
echo "  750 kbit/s cap:   $(stream 750)"
echo "  no bandwidth cap: $(stream 1000000)"
